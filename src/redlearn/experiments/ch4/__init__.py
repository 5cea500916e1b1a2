"""Chapter 4: task combination on the 3-DOF planar arm, with analytic and learnt kinematics.

:mod:`.cases` (§4.3's three cases), :mod:`.lwpr` (§4.2, Fig 4.2, Table 4.1), :mod:`.xcsf`
(§4.4, Fig 4.8-4.10), :mod:`.ablation` (what separates the readings of Table 4.1),
:mod:`.compare` (LWPR and XCSF on identical data, §4.5), :mod:`.ssgpr` (SSGPR models, not in the
thesis), :mod:`.data` and :mod:`.xcsf_data` (the seeded data files), :mod:`.figures`,
:mod:`.geometry` (the geometric answers that judge the controllers).

The summary and figure jobs import :mod:`.lwpr_figures`, :mod:`.xcsf_figures` and
:mod:`.compare_figures`, which load no learner, simulator or control loop.
"""
