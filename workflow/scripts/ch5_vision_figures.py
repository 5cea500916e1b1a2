"""Snakemake script: the vision stage's figures (issue 29)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import matplotlib

matplotlib.use("Agg")  # no display in a job

import pandas as pd

from redlearn.experiments.ch5 import vision, vision_figures
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    runs = [tuple(r) for r in p.runs]
    frame_paths = dict(zip(runs, smk.input.frames, strict=True))
    shown = vision_figures.shown_runs(runs)
    frames = {f"{exp} ({body}, {config}, seed {seed})":
              vision.load_snapshot(frame_paths[(exp, body, config, seed)])
              for exp, (exp, body, config, seed) in shown.items()}
    vision_figures.frames_figure(frames).savefig(smk.output.frames, dpi=150)
    acc = pd.read_csv(smk.input.accuracy)
    vision_figures.depth_figure(acc).savefig(smk.output.depth, dpi=150)
    curves = {(b, int(s)): pd.read_csv(path)
              for (b, s), path in zip(p.curves, smk.input.curves, strict=True)}
    vision_figures.learning_figure(curves).savefig(smk.output.learning, dpi=150)
    circle = {r: pd.read_parquet(path) for r, path in zip(runs, smk.input.ts, strict=True)
              if r[0] == "circle"}
    ch5 = ((int(p.ch5_seeds[0]), pd.read_parquet(smk.input.ch5_circle[0]))
           if smk.input.ch5_circle else None)
    if circle:
        fig = vision_figures.circle_figure(circle, ch5, {**p.circle, "board": p.board})
    else:
        fig = vision_figures.frames_figure({})  # no circle in this profile: an empty figure
    fig.savefig(smk.output.circle, dpi=150)
