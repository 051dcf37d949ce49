"""Command line interface: ``ndosmc {paper,simulate,ssp,validate,sweep,bench}``."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from collections.abc import Sequence
from pathlib import Path

from ndosmc_sim import __version__, paths


def _add_fmu_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--plant", type=Path, default=None, help="plant FMU (default dist/)")
    p.add_argument("--controller", type=Path, default=None, help="controller FMU (default dist/)")


def _add_run_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    p.add_argument("--stop", type=float, default=20.0, help="stop time [s]")
    p.add_argument(
        "--order",
        choices=("gauss-seidel", "jacobi"),
        default="gauss-seidel",
        help="master order (default gauss-seidel)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _cmd_paper(args: argparse.Namespace) -> int:
    from ndosmc_sim.paper import run_paper

    report = run_paper(
        args.out,
        step=args.step,
        stop=args.stop,
        order=args.order,
        plant_fmu=args.plant,
        controller_fmu=args.controller,
        progress=False if args.no_progress else None,
    )
    for f in report.files:
        print(f)
    print()
    print((report.out_dir / "metrics.md").read_text(encoding="utf-8").split("## phi")[0])
    return 0


def _cmd_envelope(args: argparse.Namespace) -> int:
    from ndosmc_sim.envelope import NOISE_SEEDS, EnvelopeConfig, run_envelope, write_outputs

    config = EnvelopeConfig(
        stop=args.stop,
        plant_fmu=args.plant,
        controller_fmu=args.controller,
        noise_seeds=NOISE_SEEDS if args.noise else (),
    )
    if args.small:
        # The CI subset: one point per order at the ideal rate, nominal airframe.
        config = dataclasses.replace(
            config, steps=(1e-3,), latencies=(0,), mass_factors=(1.0,), inertia_factors=(1.0,)
        )
    result = run_envelope(config, n_workers=args.workers)
    for path in write_outputs(result, args.out):
        print(f"wrote {path}")
    return 0


def _cmd_real_vehicle(args: argparse.Namespace) -> int:
    from ndosmc_sim.real_vehicle import run_real_vehicle

    report = run_real_vehicle(
        args.out, stop=args.stop, plant_fmu=args.plant, controller_fmu=args.controller
    )
    for label, done in report.completed.items():
        state = "completed" if done else f"ended early: {report.ended_early[label]}"
        print(f"{label}: {state}")
    for path in report.files:
        print(f"wrote {path}")
    return 0


def _cmd_simulate(args: argparse.Namespace) -> int:
    from ndosmc_sim.fmu import parse_assignments
    from ndosmc_sim.master import simulate_closed_loop
    from ndosmc_sim.metrics import run_metrics
    from ndosmc_sim.presets import preset

    ctrl = preset(args.preset, args.mode)
    ctrl.update(parse_assignments(args.controller_param))
    record = None
    if args.record:
        record = [n.strip() for item in args.record for n in item.split(",") if n.strip()]
    res = simulate_closed_loop(
        args.plant,
        args.controller,
        step=args.step,
        stop=args.stop,
        order=args.order,
        plant_params=parse_assignments(args.plant_param),
        controller_params=ctrl,
        record=record,
        progress=False if args.no_progress else None,
        plant_interface=args.plant_interface,
        solver=args.solver,
    )
    if args.csv:
        print(f"wrote {res.to_csv(args.csv)}")
    if args.metrics or not args.csv:
        ms = run_metrics(res, injection_time=args.injection_time)
        print(
            f"{'channel':8} {'overshoot':>11} {'recovery[s]':>12} {'steady err':>11} "
            f"{'IAE':>10} {'RMS err':>10} {'chatter':>10} {'RMS d-dhat':>11}"
        )
        for ch, m in ms.items():
            rec = f"{m.recovery_time:.4f}" + ("" if m.recovered else "+")
            print(
                f"{ch:8} {m.overshoot:11.3e} {rec:>12} {m.steady_state_error:11.3e} "
                f"{m.iae:10.3e} {m.rms_error:10.3e} {(m.chattering or 0):10.3e} "
                f"{(m.rms_observer_error or 0):11.3e}"
            )
    return 0


def _cmd_ssp(args: argparse.Namespace) -> int:
    from ndosmc_sim.ssp import run_ssp_fmpy, run_ssp_libcosim, write_ssp

    kwargs = {}
    if args.connected_only:
        kwargs = {"extra_plant_outputs": (), "extra_controller_outputs": ()}
    out = write_ssp(
        args.out, plant_fmu=args.plant, controller_fmu=args.controller, stop=args.stop, **kwargs
    )
    print(f"wrote {out}")
    runners = {"fmpy": run_ssp_fmpy, "libcosim": run_ssp_libcosim}
    chosen = list(runners) if args.run == "both" else ([] if args.run == "none" else [args.run])
    for name in chosen:
        res = runners[name](out, step=args.step)
        print(f"{name}: {len(res)} samples, t = {res.time[0]:g}..{res.time[-1]:g} s")
        if args.csv_dir:
            print(f"wrote {res.to_csv(Path(args.csv_dir) / f'ssp_{name}.csv')}")
    return 0


def _cmd_validate(args: argparse.Namespace) -> int:
    from ndosmc_sim.validate import check_fmutool, validate_fmpy

    fmus = args.fmu or [paths.plant_fmu(), paths.controller_fmu()]
    failed = False
    for fmu in fmus:
        if not Path(fmu).is_file():
            print(f"{fmu}: missing (build it first)")
            failed = True
            continue
        checks = []
        if args.tool in ("fmpy", "all"):
            checks.append(validate_fmpy(fmu))
        if args.tool in ("fmutool", "all"):
            checks.append(check_fmutool(fmu))
        for report in checks:
            print(report.summary())
            failed |= not report.ok
    return 1 if failed else 0


def _int_list(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated integers, got {text!r}"
        ) from None


def _mode_list(text: str) -> tuple[int | str, ...]:
    """``2,0`` or ``ndosmc,traditional_smc`` (checked against the FMU's Mode later)."""
    items = [v.strip() for v in text.split(",") if v.strip()]
    if not items:
        raise argparse.ArgumentTypeError(f"expected comma-separated modes, got {text!r}")
    return tuple(int(v) if v.lstrip("-").isdigit() else v for v in items)


def _float_pair(text: str) -> tuple[float, float]:
    parts = [float(v) for v in text.split(",")]
    if len(parts) == 1:
        return parts[0], parts[0]
    if len(parts) == 2:
        return parts[0], parts[1]
    raise argparse.ArgumentTypeError(f"expected SIGMA or SIGMA_POS,SIGMA_RATE, got {text!r}")


def _cmd_sweep(args: argparse.Namespace) -> int:
    from ndosmc_sim.sweep import (
        SweepConfig,
        Uniform,
        default_distributions,
        run_sweep,
        summarize,
        summary_markdown,
        write_outputs,
    )

    dists = default_distributions()
    for item in args.range or []:
        name, sep, bounds = item.partition("=")
        name = name.strip()
        if not sep or name not in dists:
            print(f"error: --range {item!r}: expected NAME=LO,HI with NAME in {list(dists)}")
            return 2
        lo, hi = (float(v) for v in bounds.split(","))
        dists[name] = Uniform(lo, hi, relative=dists[name].relative)
    pos, rate = args.noise_sigma if args.noise_sigma else (0.0, 0.0)
    config = SweepConfig(
        runs=args.runs,
        seed=args.seed,
        modes=args.compare_modes or ((args.mode,) if args.mode is not None else None),
        preset=args.preset,
        stop=args.stop,
        step=args.step,
        noise_sigma_pos=pos,
        noise_sigma_rate=rate,
        distributions=dists,
        plant_fmu=str(args.plant) if args.plant else None,
        controller_fmu=str(args.controller) if args.controller else None,
        fail_run_ids=args.fail_run_ids or (),
    )
    result = run_sweep(
        config,
        scheduler=args.scheduler,
        n_workers=args.workers,
        progress=False if args.no_progress else None,
    )
    for f in write_outputs(result, args.out, plots=not args.no_plots):
        print(f"wrote {f}")
    print()
    print(summary_markdown(summarize(result)).split("\n## ")[0])
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from ndosmc_sim.bench import run_bench, write_report

    report = run_bench(
        stop=args.stop,
        step=args.step,
        repeat=args.repeat,
        n_instances=args.instances,
        variants=args.variants,
        plant_fmu=args.plant,
        controller_fmu=args.controller,
        profile=not args.no_profile,
        log=lambda msg: print(msg, file=sys.stderr),
    )
    files = write_report(report, args.out)
    print(files[0].read_text(encoding="utf-8"))
    for f in files:
        print(f"wrote {f}")
    return 0


_MODE_HELP = (
    "controller mode: a value or item name of the controller FMU's Mode enumeration "
    "(e.g. 2 or ndosmc)"
)

_SWEEP_HELP = """\
Monte Carlo robustness sweep of the closed loop (fmpy master, Gauss-Seidel) on Dask.
Each run draws, independently and uniformly: d_amp1..d_amp4 ~ U[0.5, 1.5] x nominal;
dist_omega ~ U[0.2, 0.8] rad/s; dist_onset ~ U[4, 8] s; alpha1..alpha4 ~ U[0, 2] x nominal;
phi0, theta0, psi0 ~ U[-0.1, 0.1] rad (nominal: the plant FMU's start values).
Optional sensor noise: Gaussian N(0, sigma^2) added by the master to every measured value
before it reaches the controller (sigma_pos on phi/theta/psi/z, sigma_rate on the rates),
a per-run seed. Run i draws from numpy Generator(PCG64(SeedSequence(seed, spawn_key=(i, 0)))),
so the same seed gives the same inputs and the same table. Writes OUT/runs.csv,
OUT/summary.md, OUT/summary.json and OUT/*.png.
"""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``ndosmc``."""
    parser = argparse.ArgumentParser(
        prog="ndosmc", description="NDOSMC quadrotor FMUs: paper reproduction and tooling"
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("paper", help="run the paper scenario (Figs 4-11, Table 2)")
    p.add_argument("--out", type=Path, default=Path("out"), help="output directory")
    _add_run_args(p)
    _add_fmu_args(p)
    p.set_defaults(func=_cmd_paper)

    p = sub.add_parser(
        "envelope",
        help="the real-vehicle envelope: orders x steps x latency x mass x inertia, per mode",
    )
    p.add_argument("--out", default="out/envelope", help="output folder")
    p.add_argument("--stop", type=float, default=20.0, help="stop time of each flight (s)")
    p.add_argument("--workers", type=int, default=None, help="Dask workers (default: cores)")
    p.add_argument("--small", action="store_true", help="a small subset of the grid")
    p.add_argument(
        "--noise", action="store_true", help="the second pass: sensor noise, three seeds"
    )
    p.add_argument("--plant", default=None, help="plant FMU (default dist/Quadrotor.fmu)")
    p.add_argument("--controller", default=None, help="controller FMU")
    p.set_defaults(func=_cmd_envelope)

    p = sub.add_parser(
        "real-vehicle",
        help="fly the paper's scenario as a real vehicle (thrust commands, NED, 5 ms hold, noise)",
    )
    p.add_argument("--out", default="out", help="output folder (writes OUT/real_vehicle/)")
    p.add_argument("--stop", type=float, default=20.0, help="stop time (s)")
    p.add_argument("--plant", default=None, help="plant FMU (default dist/Quadrotor.fmu)")
    p.add_argument("--controller", default=None, help="controller FMU")
    p.set_defaults(func=_cmd_real_vehicle)

    p = sub.add_parser("simulate", help="run the closed loop once")
    _add_run_args(p)
    _add_fmu_args(p)
    p.add_argument("--mode", default=None, help=_MODE_HELP)
    p.add_argument("--preset", choices=("default", "paper"), default="default")
    p.add_argument(
        "-p", "--plant-param", action="append", metavar="NAME=VALUE", help="plant start value"
    )
    p.add_argument(
        "-c",
        "--controller-param",
        action="append",
        metavar="NAME=VALUE",
        help="controller start value",
    )
    p.add_argument("--record", action="append", metavar="NAMES", help="comma-separated names")
    p.add_argument(
        "--plant-interface",
        choices=("CoSimulation", "ModelExchange"),
        default=None,
        help="how the master runs the plant (default: CS if the plant offers it)",
    )
    p.add_argument(
        "--solver",
        choices=("cvode", "rk4"),
        default="cvode",
        help="integrator of a Model Exchange plant",
    )
    p.add_argument("--csv", type=Path, default=None, help="write the result as CSV")
    p.add_argument("--metrics", action="store_true", help="print the metrics")
    p.add_argument(
        "--injection-time",
        type=float,
        default=None,
        help="for the metrics (default: the run's dist_onset, else the plant FMU's)",
    )
    p.set_defaults(func=_cmd_simulate)

    p = sub.add_parser("ssp", help="write dist/QuadrotorNDOSMC.ssp (and optionally run it)")
    p.add_argument("--out", type=Path, default=None, help="SSP path (default dist/)")
    p.add_argument("--stop", type=float, default=20.0, help="DefaultExperiment stop time")
    p.add_argument("--step", type=float, default=1e-3, help="step of the optional runs")
    p.add_argument("--run", choices=("none", "fmpy", "libcosim", "both"), default="none")
    p.add_argument("--csv-dir", type=Path, default=None, help="write run results here")
    p.add_argument("--connected-only", action="store_true", help="list only connected variables")
    _add_fmu_args(p)
    p.set_defaults(func=_cmd_ssp)

    p = sub.add_parser("validate", help="fmpy validate_fmu and fmutool -check")
    p.add_argument("fmu", nargs="*", type=Path, help="FMUs (default: both in dist/)")
    p.add_argument("--tool", choices=("fmpy", "fmutool", "all"), default="all")
    p.set_defaults(func=_cmd_validate)

    p = sub.add_parser(
        "sweep",
        help="Monte Carlo robustness sweep on Dask",
        description=_SWEEP_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--runs", type=int, default=100, help="number of draws (default 100)")
    p.add_argument("--seed", type=int, default=0, help="seed of the draws (default 0)")
    p.add_argument("--mode", default=None, help=_MODE_HELP + " (default: the FMU's)")
    p.add_argument(
        "--compare-modes",
        type=_mode_list,
        default=None,
        metavar="M,M",
        help="run every draw in each of these modes, e.g. 2,0 (overrides --mode)",
    )
    p.add_argument("--preset", choices=("default", "paper"), default="default")
    p.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    p.add_argument("--stop", type=float, default=20.0, help="stop time [s] (default 20)")
    p.add_argument(
        "--noise-sigma",
        type=_float_pair,
        default=None,
        metavar="POS[,RATE]",
        help="sensor noise sigma on angles/z [rad, m] and on the rates (default: no noise)",
    )
    p.add_argument(
        "--range",
        action="append",
        metavar="NAME=LO,HI",
        help="replace a distribution by U[LO, HI] (x nominal for d_amp* and alpha*)",
    )
    p.add_argument(
        "--workers", type=int, default=None, help="LocalCluster workers (default: one per core)"
    )
    p.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="connect to this Dask scheduler instead of starting a LocalCluster",
    )
    p.add_argument("--out", type=Path, default=Path("out/sweep"), help="output directory")
    p.add_argument("--no-plots", action="store_true", help="no PNG plots")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--fail-run-ids",
        type=_int_list,
        default=None,
        metavar="I,J",
        help="test hook: give these runs an invalid mass (m = -1) so that they fail",
    )
    _add_fmu_args(p)
    p.set_defaults(func=_cmd_sweep)

    p = sub.add_parser(
        "bench",
        help="benchmark the closed loop: fmpy master, libcosim, NumPy, PythonFMU",
        description="Times the paper's scenario driven by (a) the project's fmpy master, "
        "(b) libcosim, (c) plain Python/NumPy and (d) PythonFMUs under the fmpy master, side by "
        "side in one run; profiles (a); measures memory per FMU instance and the serialized "
        "FMU-state size. Writes OUT/closed_loop.md (a section for BENCHMARKS.md) and .json.",
    )
    p.add_argument("--out", type=Path, default=Path("out/bench"), help="output directory")
    p.add_argument("--stop", type=float, default=20.0, help="simulated time [s] (default 20)")
    p.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    p.add_argument("--repeat", type=int, default=3, help="runs per variant (median reported)")
    p.add_argument("--instances", type=int, default=1000, help="instances for the memory figure")
    p.add_argument(
        "--variants",
        type=lambda text: tuple(v.strip() for v in text.split(",") if v.strip()),
        default=("a", "a0", "b", "b_bare", "b2", "c", "d"),
        help="comma-separated subset of a,a0,b,b_bare,b2,c,d (b2 needs the ecos extra)",
    )
    p.add_argument("--no-profile", action="store_true", help="skip the profile of (a)")
    _add_fmu_args(p)
    p.set_defaults(func=_cmd_bench)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``ndosmc`` console script."""
    from ndosmc_sim.metadata import UnknownModeError

    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except (FileNotFoundError, UnknownModeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
