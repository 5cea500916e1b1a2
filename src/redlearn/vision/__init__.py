"""Vision for the operational positions (issue 29, §7.2.3, Fig 7.1): cameras, detection,
triangulation and the state estimator over the delayed, noisy estimate."""
