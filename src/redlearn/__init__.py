"""redlearn: learning models to control redundancy in robotics (Salaün, 2010), reproduced."""

__version__ = "0.1.0"
