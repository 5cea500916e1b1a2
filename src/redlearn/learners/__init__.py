"""Learners of the thesis: LWPR (§2.1.4) and XCSF (§2.1.5), behind one estimator API.

Both learn incrementally (``update`` one sample, ``partial_fit`` a stream in order), predict
(``predict``) and give Jacobians (``predict_J``), and save/load without pickle.
"""
