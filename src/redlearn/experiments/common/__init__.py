"""What several chapters share (no chapter imports another): :mod:`.setup` (the planar arm's
robot, simulation and linear-algebra settings), :mod:`.learners` (LWPR and XCSF from a
parameter mapping), :mod:`.sampling` (seeded random configurations and reachable goals),
:mod:`.seeded_data` (the seeded data files), :mod:`.plotting` (matplotlib, headless, and
:func:`~.plotting.save_figure`)."""
