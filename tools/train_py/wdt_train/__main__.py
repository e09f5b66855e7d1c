"""Command line of the trainer (see tools/train_py/README.md):

    python -m wdt_train calibrate   [--tasks A..O] [--out models/reward_weights.json]
    python -m wdt_train train       --policy pirl|nprl|pirl_no_snr|pirl_no_ls --out models/pirl.wdtm
    python -m wdt_train fig4        --pirl models/pirl.tasks.csv --nprl models/nprl.tasks.csv
    python -m wdt_train interpret   --model models/pirl.wdtm [--map maps/P.yaml --target 7 --out docs/images]
    python -m wdt_train classifier  [--train-maps A..O] [--test-maps P..U] [--out models/link_state.wdtm]
    python -m wdt_train evaluate    --ray ADDRESS --shards N --out OUT -- <wdt_bench arguments>
    python -m wdt_train train ... --ray ADDRESS --workers W       (rollout workers as Ray actors)
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import asdict

from wdt_train.ppo import PpoConfig
from wdt_train.rewards import POLICIES


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--maps-dir", default="maps", help="folder of <X>.yaml map files (default: maps)")
    p.add_argument("--field-cache", default="build/field_cache", help="on-disk cache of traced fields")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=1, help="env threads (VecEnv pool, default 1)")
    p.add_argument("--torch-threads", type=int, default=1,
                   help="torch threads (default 1: on the loaded 2-core box 2 threads ran ~30x slower)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m wdt_train", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)

    t = sub.add_parser("train", help="PPO over the curriculum, export .wdtm")
    t.add_argument("--policy", choices=POLICIES, required=True)
    t.add_argument("--out", required=True, help="the .wdtm to write; logs/checkpoint beside it")
    t.add_argument("--tasks", default="A..O", help="maps and/or tasks in order: 'A..O', 'A1,A2', 'path.yaml:1'")
    t.add_argument("--weights", default="models/reward_weights.json", help="reward weights from calibrate")
    t.add_argument("--envs", type=int, default=16)
    t.add_argument("--max-episodes-per-task", type=int, default=1000)
    t.add_argument("--mlp", type=int, nargs="*", default=[64], help="Linear layer widths before the GRU")
    t.add_argument("--hidden", type=int, default=64, help="GRU hidden size (paper's code: 3)")
    t.add_argument("--activation", default="tanh", choices=["tanh", "relu", "elu"])
    t.add_argument("--device", default="auto", help="auto (cuda if available), cpu, cuda")
    t.add_argument("--resume", action="store_true", help="continue from <out>.ckpt.pt")
    t.add_argument("--horizon", type=int, default=0, help="primitives per episode (0: simulator default 1000)")
    t.add_argument("--max-updates", type=int, default=0, help="stop after this many PPO updates (0: no cap)")
    t.add_argument("--ray", default=None, metavar="ADDRESS",
                   help="train with rollout workers as Ray actors on the cluster at ADDRESS (docs/scale.md)")
    t.add_argument("--workers", type=int, default=1, help="with --ray: rollout workers, --envs envs each")
    t.add_argument("--regime", choices=("curriculum", "multitask"), default="curriculum",
                   help="curriculum: the paper's tasks in order (Fig. 4); multitask: episodes drawn across all "
                        "--tasks, --updates in stages of --stage-updates (the shipped models)")
    t.add_argument("--updates", type=int, default=600, help="multitask: PPO updates in all (default 600)")
    t.add_argument("--stage-updates", type=int, default=25,
                   help="multitask: updates per stage, the checkpoint / --resume granularity (default 25)")
    t.add_argument("--max-minutes", type=float, default=0.0,
                   help="wall-time cap of this run in minutes (0: none); the run stays resumable")
    t.add_argument("--map-features", type=int, default=0, metavar="N",
                   help="project the map CNN's 256 features to N (Linear + activation) before they meet the "
                        "26 vector features (0, the default: fed as they are)")
    t.add_argument("--random-starts", type=float, default=0.0, metavar="M",
                   help="start each episode at a free cell >= M m (geodesic) from the target, random heading "
                        "(0, the default: the map's start, as the benchmark's episodes)")
    t.add_argument("--snr-ascent-blur", type=float, default=0.0, metavar="M",
                   help="C_SNR's target nu_t: the gradient of the total SNR blurred at M m (0, the default: the "
                        "field's 8-neighbour ascent; python -m wdt_train.shaping --smooth-m compares them)")
    t.add_argument("--distance-cost", choices=("geodesic", "euclid"), default="geodesic",
                   help="the distance cost's metric (default geodesic: the decrease of the distance over the floor; "
                        "euclid: of the straight-line distance, the paper's eq. (1) first reading)")
    t.add_argument("--no-map", action="store_true", help="the pre-map contract: no local_map input, no CNN")
    t.add_argument("--bearings", action="store_true",
                   help="also feed the bearings group: (cos, sin) of every angle (AoA, AoD, phi, last heading)")
    t.add_argument("--overlap-update", action="store_true",
                   help="run each PPO update on a background thread while the next rollout is collected "
                        "(one update of policy lag; changes the algorithm, off by default)")
    d = PpoConfig()
    for k, v in asdict(d).items():
        t.add_argument(f"--{k.replace('_', '-')}", type=type(v), default=v, help=f"PPO {k} (default {v})")
    _common(t)

    c = sub.add_parser("calibrate", help="set the PIRL lambdas from heading-uniform rollouts")
    c.add_argument("--tasks", default="A..O")
    c.add_argument("--out", default="models/reward_weights.json")
    c.add_argument("--envs", type=int, default=16)
    c.add_argument("--decisions", type=int, default=64, help="decision steps per env and task")
    _common(c)

    f = sub.add_parser("fig4", help="bar chart of training episodes per task (maps A, I) and totals")
    f.add_argument("--pirl", required=True, help="PIRL <out>.tasks.csv")
    f.add_argument("--nprl", required=True, help="NPRL <out>.tasks.csv")
    f.add_argument("--out", default="models/fig4.png")
    f.add_argument("--maps", default="A,I")

    cu = sub.add_parser("curves", help="learning curves of multitask runs (training success per stage vs decisions)")
    cu.add_argument("runs", nargs="+", help="LABEL=<out>.tasks.csv")
    cu.add_argument("--out", default="models/curves.png")
    cu.add_argument("--window", type=int, default=5, help="moving mean over this many stages")

    k = sub.add_parser("classifier", help="train the WAN link-state classifier, export models/link_state.wdtm")
    k.add_argument("--train-maps", default="A..O")
    k.add_argument("--test-maps", default="P..U")
    k.add_argument("--out", default="models/link_state.wdtm")
    k.add_argument("--samples-per-task", type=int, default=2000,
                   help="observations per task (16 walks of samples/16 primitive actions)")
    k.add_argument("--epochs", type=int, default=20)
    k.add_argument("--model", choices=("gru", "mlp"), default="gru",
                   help="gru: the history since the episode started (default); mlp: the last observation only")
    k.add_argument("--layers", type=int, nargs="*", default=[32], help="Linear-ReLU widths before the GRU / head")
    k.add_argument("--hidden", type=int, default=32, help="GRU state size")
    k.add_argument("--lr", type=float, default=3e-3)
    k.add_argument("--batch", type=int, default=256, help="walks per update")
    k.add_argument("--chunk", type=int, default=32, help="steps per truncated back-propagation")
    k.add_argument("--compare", nargs="*", default=[],
                   help=".wdtm classifiers to score on the same test walks (e.g. the previous model)")
    _common(k)

    i = sub.add_parser("interpret", help="Fig. 6: moving-direction histograms and input gradients at LOS / 1-NLOS / 2+-NLOS cells")
    i.add_argument("--model", required=True, help="<X>.wdtm or <X>.ckpt.pt")
    i.add_argument("--map", default="maps/P.yaml", help="map YAML (default: test map P)")
    i.add_argument("--target", type=int, default=7, help="target id whose field has all three link states")
    i.add_argument("--out", default="docs/images", help="folder for fig6*.png and fig6.json")
    i.add_argument("--samples", type=int, default=1000, help="noisy wireless draws per position")
    i.add_argument("--phi-deg", type=float, default=None,
                   help="robot heading (world, deg) at the positions (default: uniform, one per draw)")
    i.add_argument("--field-cache", default=".cache/wdt/fields", help="on-disk cache of traced fields")
    i.add_argument("--seed", type=int, default=1)
    i.add_argument("--min-tx-distance", type=float, default=3.0, help="skip cells nearer the Tx than this (m)")
    i.add_argument("--fig4-logs", nargs=2, metavar=("PIRL_CSV", "NPRL_CSV"),
                   help="also write <out>/fig4.json: training episodes per category, PIRL vs NPRL")

    e = sub.add_parser("evaluate", help="wdt_bench in --shard parts as Ray tasks, merged (docs/scale.md)")
    e.add_argument("--ray", required=True, metavar="ADDRESS", help="Ray cluster address (host:port, or auto)")
    e.add_argument("--shards", type=int, default=2, help="parts of the episode list, one Ray task each")
    e.add_argument("--out", default="results/latest", help="folder of the merged reports")
    e.add_argument("--bench", default="build/release/bench/wdt_bench", help="the wdt_bench executable")
    e.add_argument("bench_args", nargs=argparse.REMAINDER, help="-- then the wdt_bench arguments")

    a = ap.parse_args(argv)
    if a.cmd == "train":
        from wdt_train.train import TrainConfig, train

        ppo = {k2: getattr(a, k2) for k2 in asdict(d)}
        cfg = TrainConfig(policy=a.policy, out=a.out, tasks=a.tasks, maps_dir=a.maps_dir, weights=a.weights,
                          envs=a.envs, threads=a.threads, torch_threads=a.torch_threads, seed=a.seed, max_episodes_per_task=a.max_episodes_per_task,
                          mlp=list(a.mlp), hidden=a.hidden, activation=a.activation, device=a.device,
                          field_cache=a.field_cache, ppo=ppo, max_updates_total=a.max_updates,
                          horizon=a.horizon, regime=a.regime, updates=a.updates, stage_updates=a.stage_updates,
                          max_minutes=a.max_minutes, use_map=not a.no_map, overlap_update=a.overlap_update,
                          random_starts=a.random_starts, map_features=a.map_features, bearings=a.bearings,
                          snr_ascent_blur_m=a.snr_ascent_blur, distance_cost=a.distance_cost)
        if a.ray:
            if a.resume:
                raise ValueError("--resume: not with --ray")
            if a.overlap_update:
                raise ValueError("--overlap-update: not with --ray")
            if a.random_starts:
                raise ValueError("--random-starts: not with --ray")
            if a.snr_ascent_blur:
                raise ValueError("--snr-ascent-blur: not with --ray")
            if a.distance_cost != "geodesic":
                raise ValueError("--distance-cost: not with --ray")
            from wdt_train.ray_train import train_ray

            train_ray(cfg, a.ray, a.workers)
        else:
            train(cfg, resume=a.resume)
    elif a.cmd == "evaluate":
        from wdt_train.ray_eval import evaluate_ray

        args = a.bench_args[1:] if a.bench_args[:1] == ["--"] else a.bench_args
        evaluate_ray(a.ray, a.shards, args, a.out, bench=a.bench)
    elif a.cmd == "calibrate":
        from wdt_train import calibrate

        calibrate.run(a.tasks, a.maps_dir, a.out, a.envs, a.decisions, a.seed, a.threads, a.field_cache)
    elif a.cmd == "fig4":
        from wdt_train import fig4

        print(fig4.plot(a.pirl, a.nprl, a.out, maps=tuple(m.strip() for m in a.maps.split(","))))
    elif a.cmd == "curves":
        from wdt_train import curves

        print(curves.plot(curves.parse_runs(a.runs), a.out, window=a.window))
    elif a.cmd == "interpret":
        import math

        import torch

        from wdt_train import interpret

        torch.set_num_threads(1)  # the shared 2-core box (see README, Threads)
        summary = interpret.run(a.model, a.map, a.target, a.out, field_cache=a.field_cache, samples=a.samples,
                                phi=None if a.phi_deg is None else math.radians(a.phi_deg), seed=a.seed,
                                min_tx_distance=a.min_tx_distance)
        print(interpret.format_summary(summary))
        if a.fig4_logs:
            print(interpret.fig4_totals(a.fig4_logs[0], a.fig4_logs[1], f"{a.out}/fig4.json"))
    elif a.cmd == "classifier":
        from wdt_train import classifier

        classifier.run(a)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (ValueError, FileNotFoundError, ImportError) as exc:
        print(f"wdt_train: error: {exc}", file=sys.stderr)
        sys.exit(2)
