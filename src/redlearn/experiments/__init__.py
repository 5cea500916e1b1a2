"""The thesis's experiments, one package per chapter.

* :mod:`.common` — what several chapters share: the planar arm's setup, the learner factories,
  the seeded random configurations and goals, the seeded data files, the figure helpers.
* :mod:`.ch4` — task combination on the 3-DOF planar arm, LWPR and XCSF kinematics (ch. 4).
* :mod:`.ch5` — iCub's left arm: initialisation, tasks, the numpad (ch. 5).
* :mod:`.ch6` — learnt inverse dynamics: bootstrap, tasks, perturbation, readings (ch. 6).

A chapter imports :mod:`.common` and itself, never another chapter. Nothing is imported here:
a workflow job loads only the modules it uses.
"""
