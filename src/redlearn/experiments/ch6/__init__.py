"""Chapter 6: learnt inverse dynamics. :mod:`.inverse_dynamics` (§6.1.1's bootstrap, Fig 6.1),
:mod:`.tasks` (Fig 6.2-6.4), :mod:`.xcsf` (§6.1.2, Fig 6.5), :mod:`.online`,
:mod:`.perturb` (§6.2, Fig 6.7-6.8), :mod:`.joint` (kinematics and dynamics learnt at once),
:mod:`.sizes` (§6.3), :mod:`.readings`, :mod:`.readings_figures` and :mod:`.stability` (the
readings of the thesis's setup and why a learnt model loses the arm), :mod:`.data` (the seeded
data files).

The summary and figure jobs import :mod:`.id_figures`, :mod:`.tasks_figures`,
:mod:`.xcsf_figures`, :mod:`.perturb_figures`, :mod:`.joint_figures` and
:mod:`.readings_figures`, which load no learner, simulator or control loop.
"""
