"""The `hexa-uq` command: nominal | mc | sensitivity | convergence | surrogate | report."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager, nullcontext
from functools import partial
from pathlib import Path
from typing import Any

from . import signals
from .flight import (
    CONTROLLER_MEASURED,
    CONTROLLER_NOMINAL,
    DENSE_OUTPUT_INTERVAL_S,
    STUDY_OUTPUT_INTERVAL_S,
    RunSettings,
    Timing,
)
from .fmu.archive import default_fmu_dir
from .modes.cosim import RECOMMENDED_STEP_S, STABLE_STEP_LIMIT_S
from .modes.ensemble import CHUNK_MEMORY_BYTES
from .modes.registry import MODES
from .samplers.box import P_RANGE_PA, T_RANGE_K, Box
from .samplers.distributions import signatures
from .samplers.inputs import ALTITUDE_RANGE_M, AMBIENT_MODELS, BOX, InputSpace
from .samplers.registry import SAMPLERS, draw
from .samplers.uncertain import UncertainInput, UncertainInputError, parse_uncertain
from .study.design import Design, read_samples
from .study.parameters import check_space
from .study.ranges import check_box
from .study.store import PlanMismatch
from .study.workers import default_workers

# The study's modules (Dask, xarray, Zarr, matplotlib) are imported by the
# commands that need them, and only when they do: `--help`, parsing and an
# in-process study without `--store-signals all` never load Dask, xarray or Zarr.

# Each option shared by several subcommands is declared once, in one of the
# groups below; a subcommand declares only the options that are its own.


def add_flight_options(parser: argparse.ArgumentParser) -> None:
    """How each sample is flown, and where: --out, --mode, --step, --controller-ambient, --fmu-dir."""
    parser.add_argument("--out", type=Path, required=True, help="output directory (created; resumed if it exists)")
    parser.add_argument(
        "--mode",
        choices=list(MODES),
        default="closed-loop",
        help="; ".join(f"{m.name}: {m.summary}" for m in MODES.values()) + " (default %(default)s)",
    )
    parser.add_argument(
        "--step",
        type=float,
        default=0.001,
        help=f"co-simulation communication step, s (default 0.001, the paper's controller period). "
        f"{RECOMMENDED_STEP_S * 1e3:g} ms or less is recommended; steps above the stable limit of about "
        f"{STABLE_STEP_LIMIT_S * 1e3:g} ms are refused. Must divide the output interval "
        "(--output-interval; 0.01 s for nominal).",
    )
    parser.add_argument(
        "--controller-ambient",
        choices=[CONTROLLER_NOMINAL, CONTROLLER_MEASURED],
        default=CONTROLLER_NOMINAL,
        help="nominal: the controller keeps its design densities at 20 degC, 1 atm (the paper); "
        "measured: it is told each sample's true T and p",
    )
    parser.add_argument("--fmu-dir", type=Path, default=None, help=f"where the FMUs are (default {default_fmu_dir()})")


def add_cluster_options(parser: argparse.ArgumentParser, resumable: bool = True) -> None:
    """Where the samples fly: --workers, --scheduler, --restart (a resumable study), --chunk."""
    parser.add_argument(
        "--workers",
        type=int,
        default=None,
        help=f"LocalCluster worker processes (default all cores: {default_workers()})",
    )
    parser.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler, e.g. tcp://host:8786")
    if resumable:
        parser.add_argument("--restart", action="store_true", help="discard samples already in --out and fly all again")
    parser.add_argument(
        "--chunk",
        type=int,
        default=None,
        help="--mode ensemble: samples per FMU instance and Dask task (default: spread over the workers, "
        f"at most what fits in {CHUNK_MEMORY_BYTES // 2**20} MiB of records)",
    )


STORE_SIGNALS = ("none", "all")


def add_record_options(parser: argparse.ArgumentParser, store: bool = True) -> None:
    """What a study records and keeps: --output-interval and (a resumable study) --store-signals."""
    parser.add_argument(
        "--output-interval",
        type=float,
        default=STUDY_OUTPUT_INTERVAL_S,
        metavar="S",
        help=f"seconds between the recorded instants of every sample: the statistics, bands, figures and stored "
        f"histories are at these instants (default %(default)s; {DENSE_OUTPUT_INTERVAL_S} records every "
        f"instant the FMUs output). A whole multiple of {DENSE_OUTPUT_INTERVAL_S} s that divides 150 s.",
    )
    if store:
        parser.add_argument(
            "--store-signals",
            choices=STORE_SIGNALS,
            default="none",
            help="none: keep each sample's history in its runs/ file only (what resuming needs); all: also write "
            "every signal of every successful sample to histories.zarr (xarray), the runs/ files then keep only "
            "their metadata (default %(default)s)",
        )


def add_seed_option(parser: argparse.ArgumentParser, help: str | None = None) -> None:
    """--seed: what makes a drawn design reproducible."""
    parser.add_argument("--seed", type=int, default=1, help=help)


def add_box_options(parser: argparse.ArgumentParser) -> None:
    """--T-range (K) and --p-range (Pa): the box a design is drawn in, the paper's by default."""
    for option, default, unit in (("--T-range", T_RANGE_K, "K"), ("--p-range", P_RANGE_PA, "Pa")):
        parser.add_argument(option, nargs=2, type=float, default=default, metavar=("LOW", "HIGH"), help=unit)


def uncertain_option(text: str) -> UncertainInput:
    """--uncertain's argparse type: the parser's reason becomes argparse's message."""
    try:
        return parse_uncertain(text)
    except UncertainInputError as e:
        raise argparse.ArgumentTypeError(str(e)) from e


def add_input_options(parser: argparse.ArgumentParser) -> None:
    """What is uncertain: --ambient (the ambient model), --altitude-range, --uncertain (repeatable)."""
    parser.add_argument(
        "--ambient",
        choices=AMBIENT_MODELS,
        default=BOX,
        help="the ambient model. box: T and p independent uniform on --T-range, --p-range (the paper); "
        "site-altitude: the site altitude uniform on --altitude-range and T uniform on --T-range, p from the "
        "barometric formula p0 (1 - L h / T)^(g0 M / (R L)) (the ISA troposphere's, with the sampled T at its "
        "base: 0 degC at 2000 m gives the paper's 0.7739 atm), so T and p are correlated; nominal: T and p at "
        "the FMU's 20 degC, 1 atm. An --uncertain T_amb or p_amb replaces the model's own (default %(default)s)",
    )
    parser.add_argument(
        "--altitude-range",
        nargs=2,
        type=float,
        default=ALTITUDE_RANGE_M,
        metavar=("LOW", "HIGH"),
        help="m, --ambient site-altitude (default 0 2000)",
    )
    parser.add_argument(
        "--uncertain",
        action="append",
        type=uncertain_option,
        default=[],
        metavar="NAME=DIST(ARGS)",
        help="draw the FMU parameter NAME (causality parameter, fixed or tunable; e.g. m_t, V, J[3], T_amb) "
        "from DIST, in the FMU's unit; repeatable, each one more dimension of the sampler. Distributions and "
        f"their scipy.stats mapping: {signatures()}. E.g. m_t=normal(9.392,0.05), V=triangular(5.2,5.3,5.4)",
    )


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="hexa-uq", description=__doc__)
    commands = top.add_subparsers(dest="command", required=True)

    nominal = commands.add_parser("nominal", help="fly the paper's mission at 20 degC, 1 atm; figures and metrics")
    add_flight_options(nominal)

    mc = commands.add_parser("mc", help="Monte Carlo over ambient temperature and pressure (the paper's Section 5)")
    add_flight_options(mc)
    add_cluster_options(mc)
    add_record_options(mc)
    mc.add_argument("--n", type=int, default=100, help="number of samples (default 100)")
    add_seed_option(mc, help="random seed (default 1)")
    mc.add_argument(
        "--sampler", choices=list(SAMPLERS), default="mc", help="plain Monte Carlo, Latin hypercube, Sobol'"
    )
    add_box_options(mc)
    add_input_options(mc)
    mc.add_argument(
        "--samples", type=Path, default=None, help="fly exactly the rows of this CSV (columns T_amb in K, p_amb in Pa)"
    )
    mc.add_argument("--no-report", action="store_true", help="skip the figures and report.md")

    sensitivity = commands.add_parser(
        "sensitivity", help="Sobol' indices (SALib, Saltelli design) of the final altitude and peak horizontal error"
    )
    add_flight_options(sensitivity)
    add_cluster_options(sensitivity)
    add_record_options(sensitivity)
    sensitivity.add_argument(
        "--base",
        type=int,
        default=64,
        help="base samples N (runs: N (d + 2), d the number of uncertain inputs: 4 N for T and p), default 64",
    )
    add_seed_option(sensitivity)
    add_box_options(sensitivity)
    add_input_options(sensitivity)

    convergence = commands.add_parser(
        "convergence",
        help="95 %% band widths against the number of samples (up to 10^4) and Sobol' indices from a "
        "Saltelli design of N (d + 2) runs; default --mode ensemble",
    )
    add_flight_options(convergence)
    add_cluster_options(convergence, resumable=False)
    add_record_options(convergence, store=False)
    convergence.set_defaults(mode="ensemble")
    convergence.add_argument("--n", type=int, default=10_000, help="Monte Carlo samples (default 10000)")
    convergence.add_argument("--base", type=int, default=2048, help="Saltelli base N, a power of 2 (default 2048)")
    add_seed_option(convergence)
    add_box_options(convergence)
    add_input_options(convergence)

    add_surrogate_command(commands)

    report = commands.add_parser("report", help="figures and report.md of a finished study")
    report.add_argument("directory", type=Path)
    report.add_argument("--nominal", type=Path, default=None, help="a `hexa-uq nominal` directory (Figs. 6-9)")
    report.add_argument("--compare", type=Path, default=None, help="a study of the other controller ambient")
    report.add_argument("--sensitivity", type=Path, default=None, help="a `hexa-uq sensitivity` directory")
    report.add_argument("--convergence", type=Path, default=None, help="a `hexa-uq convergence` directory")
    report.add_argument(
        "--ambient-compare",
        type=Path,
        action="append",
        default=[],
        help="a study of another --ambient model or other --uncertain inputs (e.g. the paper's box beside a "
        "site-altitude study): the final-error bands side by side (repeatable)",
    )
    report.add_argument("--surrogate", type=Path, default=None, help="a `hexa-uq surrogate` directory")
    return top


def add_surrogate_command(commands: Any) -> None:
    """`hexa-uq surrogate`: its own options (it flies the ensemble FMU in this process)."""
    surrogate = commands.add_parser(
        "surrogate",
        help="polynomial-chaos expansions (OpenTURNS) of the final altitude and peak horizontal error from a "
        "Latin-hypercube design through the ensemble FMU: leave-one-out and held-out errors, Sobol' indices",
    )
    surrogate.add_argument("--out", type=Path, required=True, help="output directory (created; files replaced)")
    surrogate.add_argument("--n", type=int, default=64, help="Latin-hypercube design runs (default 64)")
    surrogate.add_argument("--degree", type=int, default=4, help="total polynomial degree (default 4)")
    surrogate.add_argument("--held-out", type=int, default=200, help="fresh Monte Carlo runs to test on (default 200)")
    add_seed_option(surrogate, help="seed of the design (the held-out sample's is derived from it; default 1)")
    surrogate.add_argument(
        "--sensitivity", type=Path, default=None, help="a `hexa-uq sensitivity` directory: its indices beside the PCE's"
    )
    surrogate.add_argument("--chunk", type=int, default=None, help="vehicles per FMU instance (default: all that fit)")
    surrogate.add_argument(
        "--fmu-dir", type=Path, default=None, help=f"where the FMUs are (default {default_fmu_dir()})"
    )


def run_surrogate_command(args: argparse.Namespace) -> None:
    from .study.surrogate import run_surrogate

    run_surrogate(
        args.out,
        fmu_dir=args.fmu_dir,
        n=args.n,
        degree=args.degree,
        seed=args.seed,
        held_out=args.held_out,
        sensitivity=args.sensitivity,
        chunk=args.chunk,
    )
    print(f"surrogate: {args.out / 'surrogate.md'}")


def fmu_dir(args: argparse.Namespace) -> Path:
    """--fmu-dir, or where `make fmus` writes."""
    directory: Path = args.fmu_dir or default_fmu_dir()
    return directory


def settings_from(args: argparse.Namespace, signal_names: tuple[str, ...]) -> RunSettings:
    """The run settings of the command: its output interval (the nominal
    mission: every 0.01 s), the communication step (closed loop and ensemble:
    the output interval, the FMU steps internally)."""
    interval = getattr(args, "output_interval", DENSE_OUTPUT_INTERVAL_S)
    timing = Timing(output_interval_s=interval)
    step = args.step if args.mode == "cosim" else interval
    return RunSettings(args.mode, signal_names, timing, step_s=step, controller_ambient=args.controller_ambient)


def client_factory(args: argparse.Namespace, samples: int) -> Callable[[], AbstractContextManager[Any]]:
    """A Dask client, or None (fly in this process) where a LocalCluster
    would cost more than it saves (`study.cluster.in_process`: one worker, a
    small study, the ensemble unless --workers asks for Dask); --scheduler
    always uses its cluster."""
    from .study.cluster import InProcess, connect, in_process

    if args.workers is not None and args.workers < 1:
        raise ValueError("--workers must be at least 1")
    workers = args.workers if args.workers is not None else default_workers()
    if in_process(args.mode, samples, workers, args.scheduler, args.workers is not None):
        # The ensemble's FMU spreads each chunk over the cores itself: its chunks fly one after another.
        threads = 1 if MODES[args.mode].chunked else workers
        return partial(nullcontext, InProcess(threads))
    return partial(connect, args.workers, args.scheduler)


def checked_space(args: argparse.Namespace) -> tuple[InputSpace, dict[str, str]]:
    """The study's inputs (--ambient, --T-range, --p-range, --altitude-range,
    --uncertain) and the unit of each varied FMU variable, refused
    (ValueError) unless the mode's FMUs declare each as a parameter and
    accept every value a bounded distribution can draw."""
    box = Box(tuple(args.T_range), tuple(args.p_range))
    space = InputSpace(args.ambient, box, tuple(args.altitude_range), tuple(args.uncertain))
    if args.ambient == BOX:
        check_box(box, args.mode, fmu_dir(args))
    return space, check_space(space, args.mode, fmu_dir(args))


def run_mc(args: argparse.Namespace) -> None:
    from .study.pipeline import StudyPlan, run_study

    if args.samples is not None:
        if args.uncertain or args.ambient != BOX:
            raise ValueError("--samples flies the rows of its file; --uncertain and --ambient draw a design: give one")
        design = Design(tuple(read_samples(args.samples)), {"file": str(args.samples)})
    else:
        space, units = checked_space(args)
        source = {"sampler": args.sampler, "n": args.n, "seed": args.seed, "T_range_K": args.T_range}
        source |= {"p_range_Pa": args.p_range, "inputs": space.as_json(units)}
        design = Design(tuple(draw(args.sampler, args.n, args.seed, space)), source)
    plan = StudyPlan(settings_from(args, signals.STUDY), design, fmu_dir(args), args.chunk)
    clients = client_factory(args, len(design.samples))
    run = run_study(plan, args.out, clients, restart=args.restart, histories=args.store_signals == "all")
    summary = run.results.summary
    print(
        f"{summary['succeeded']} of {summary['samples']} samples succeeded ({summary['excluded']} excluded); "
        f"flew {run.flown} in {run.elapsed_s:.1f} s (cluster start and stop included)"
    )
    spread = summary["spread_95"]
    print(
        f"95 % band widths: horizontal {spread['horizontal_m'] * 100:.2f} cm, altitude {spread['altitude_m']:.3f} m, "
        f"attitude {spread['attitude_deg']:.3f} deg"
    )
    if not args.no_report:
        from .output.report import write_report

        print(f"report: {write_report(args.out)}")


def run_convergence_command(args: argparse.Namespace) -> None:
    from .study.convergence import run_convergence

    space, units = checked_space(args)
    summary = run_convergence(
        args.out,
        settings_from(args, signals.STUDY),
        client_factory(args, args.n + (len(space.dimensions()) + 2) * args.base),
        fmu_dir=fmu_dir(args),
        box=space,
        n=args.n,
        base=args.base,
        seed=args.seed,
        chunk=args.chunk,
        units=units,
    )
    widths = summary["final"]["band_width"]
    print(
        f"95 % band widths at n_s = {summary['monte_carlo']['succeeded']}: final altitude error "
        f"{widths['hold_offset_m']:.3f} m, peak horizontal error {widths['peak_horizontal_error_m'] * 100:.2f} cm"
    )
    print(f"figure: {args.out / 'figures' / 'convergence.png'}")


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        if args.command == "mc":
            run_mc(args)
        elif args.command == "nominal":
            from .study.nominal import run_nominal

            run_nominal(args.out, settings_from(args, signals.NOMINAL), fmu_dir(args))
        elif args.command == "sensitivity":
            from .study.sensitivity import run_sensitivity

            space, units = checked_space(args)
            run_sensitivity(
                args.out,
                settings_from(args, signals.STUDY),
                client_factory(args, (len(space.dimensions()) + 2) * args.base),
                box=space,
                base=args.base,
                seed=args.seed,
                fmu_dir=fmu_dir(args),
                restart=args.restart,
                chunk=args.chunk,
                units=units,
                histories=args.store_signals == "all",
            )
        elif args.command == "convergence":
            run_convergence_command(args)
        elif args.command == "surrogate":
            run_surrogate_command(args)
        elif args.command == "report":
            from .output.report import write_report

            print(
                write_report(
                    args.directory,
                    nominal=args.nominal,
                    compare=args.compare,
                    sensitivity=args.sensitivity,
                    convergence=args.convergence,
                    ambient_compare=args.ambient_compare,
                    surrogate=args.surrogate,
                )
            )
    except (ValueError, FileNotFoundError, PlanMismatch) as e:
        print(f"hexa-uq: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
