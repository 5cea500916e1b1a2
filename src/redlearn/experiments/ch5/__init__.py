"""Chapter 5: iCub's left arm. :mod:`.init` (§5.2, the LWPR models' initialisation),
:mod:`.tasks` (§5.3, Fig 5.2), :mod:`.board` (the numpad and the circle, Fig 5.3-5.7),
:mod:`.xcsf` (XCSF in LWPR's place, not in the thesis), :mod:`.data` (the seeded data files).

The summary and figure jobs import :mod:`.init_figures`, :mod:`.tasks_figures`,
:mod:`.board_figures` and :mod:`.xcsf_table`, which load no learner, simulator or control loop.
"""
