"""The ``robowalk`` command line: inverse dynamics, one design's analysis, the paper's
three optimization strategies and their comparison (paper Table 6, Figures 13–20).

Run ``robowalk --help`` or ``robowalk <command> --help``. Every command reads an OpenSim
model, motion and ground reaction forces (the bundled subject01 walk by default) and
writes one results folder, all or nothing: the folder is assembled in a temporary
sibling and renamed into place at the end, so an error or Ctrl-C never leaves a
half-written folder (and a previous one stays intact). Exit codes: 0 success, 2 bad
input or usage, 130 interrupted.
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import math
import os
import signal
import sys
import textwrap
import time
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

import robowalk
from robowalk import _startup, datasets
from robowalk._figures import FigurePool, FigureSpec, default_workers
from robowalk.design import DEFAULT_BOUNDS, EXTENDED_BOUNDS, Design
from robowalk.errors import ConfigError, RobowalkError
from robowalk.gait import PHASES
from robowalk.io.atomic import atomic_write_text, check_output_folder, results_directory
from robowalk.io.storage import read_storage
from robowalk.results import result_dict, write_json, write_result_files

__all__ = ["build_parser", "main"]

PROG = "robowalk"
STRATEGY_NAMES = ("hmil", "whole-gait", "per-sample")
#: Paper figure numbers of each strategy's convergence and motor/force plots.
_FIGURES = {
    "per-sample": ("14", "15"),
    "whole-gait": ("16", "17"),
    "hmil": ("18", "19"),
}
_STRATEGY_LONG = {
    "per-sample": "strategy 1, per sample (J₁)",
    "whole-gait": "strategy 2, whole gait (J₂)",
    "hmil": "strategy 3, human model in the loop (J₃)",
}
_THETA_ALIASES = ("theta", "theta_opt", "θopt", "thetaopt")
_BUNDLED_REFERENCE_LABEL = "OpenSim (spline knee)"


class _UsageError(Exception):
    """A command line that argparse refused (reported on one line, exit 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> Any:
        raise _UsageError(f"{message} (see '{self.prog} --help')")


class _Formatter(argparse.RawDescriptionHelpFormatter):
    def __init__(self, prog: str) -> None:
        super().__init__(prog, max_help_position=30, width=min(100, _terminal_width()))


def _terminal_width() -> int:
    try:
        return os.get_terminal_size().columns
    except OSError:
        return 100


# -- argument types -----------------------------------------------------------------


def _floats(text: str, what: str) -> list[float]:
    parts = [p.strip() for p in text.split(",")]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{what} {text!r}: expected comma-separated numbers"
        ) from None
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"{what} {text!r}: numbers must be finite")
    return values


def parse_design(text: str) -> Design:
    """``L,r,R,theta_opt_deg`` (m, m, m, degrees), or 7 numbers with the attachment
    offsets ``o_dx,o_dy,e_dx`` (m) appended."""
    values = _floats(text, "design")
    if len(values) not in (4, 7):
        raise argparse.ArgumentTypeError(
            f"design {text!r}: expected 4 numbers L,r,R,theta_opt_deg (m, m, m, °) "
            f"or 7 with o_dx,o_dy,e_dx (m); got {len(values)}"
        )
    names = ("L", "r", "R", "theta_opt_deg", "o_dx", "o_dy", "e_dx")
    try:
        return Design(**dict(zip(names, values, strict=False)))
    except ConfigError as e:
        raise argparse.ArgumentTypeError(f"design {text!r}: {e}") from None


def parse_bound(text: str) -> tuple[str, tuple[float, float]]:
    """``NAME=LO,HI`` for one design variable (L, r, R, o_dx, o_dy, e_dx in m;
    theta_opt_deg in degrees)."""
    name, sep, rest = text.partition("=")
    name = name.strip()
    valid = (*DEFAULT_BOUNDS, *EXTENDED_BOUNDS)
    if not sep:
        raise argparse.ArgumentTypeError(f"bound {text!r}: expected NAME=LO,HI, e.g. L=0.3,0.6")
    if name in _THETA_ALIASES:
        name = "theta_opt_deg"
    if name not in valid:
        raise argparse.ArgumentTypeError(
            f"bound {text!r}: unknown design variable {name!r}; valid: {', '.join(valid)}"
        )
    values = _floats(rest, f"bound {name}")
    if len(values) != 2:
        raise argparse.ArgumentTypeError(f"bound {text!r}: expected two numbers LO,HI")
    lo, hi = values
    if not lo < hi:
        raise argparse.ArgumentTypeError(
            f"bound {text!r}: the lower bound {lo:g} must be below the upper bound {hi:g}"
        )
    if name in ("L", "r", "R") and lo <= 0:
        raise argparse.ArgumentTypeError(f"bound {text!r}: lengths must stay positive (m)")
    return name, (lo, hi)


def parse_weights(text: str) -> tuple[float, ...]:
    values = _floats(text, "weights")
    if any(v < 0 for v in values):
        raise argparse.ArgumentTypeError(f"weights {text!r}: weights must be ≥ 0")
    return tuple(values)


class _DefaultWindow(str):
    """The ``--window`` default, SSP_L, told apart from an explicit ``--window SSP_L``
    (see :func:`_default_window`)."""

    __slots__ = ()


def _default_window(gait: robowalk.Gait) -> str:
    """The paper's left single support, unless the trial cuts it at an end and holds a
    complete right one (the bundled 3D walk): then SSP_R, with a note."""
    last = gait.n_samples - 1
    cut = [s for s in gait.segments("SSP_L") if s[0] == 0 or s[1] == last]
    whole_right = [s for s in gait.segments("SSP_R") if s[0] > 0 and s[1] < last]
    if cut and whole_right:
        print(
            f"{PROG}: note: window SSP_R: the trial cuts the left single support at its "
            f"{'start' if cut[0][0] == 0 else 'end'}"
            f"{' and end' if len(cut) > 1 else ''}; the right one is complete "
            "(give --window SSP_L for the left anyway)",
            file=sys.stderr,
        )
        return "SSP_R"
    return "SSP_L"


def parse_window(text: str) -> str | np.ndarray:
    """A phase (``SSP_L``, ``SSP_R``, ``DSP``), ``SSP``, ``all``, or sample indices and
    inclusive ranges (``10-37,85-111``)."""
    if text in (*PHASES, "SSP", "all"):
        return text
    out: list[int] = []
    try:
        for part in text.split(","):
            a, dash, b = part.strip().partition("-")
            lo = int(a)
            hi = int(b) if dash else lo
            if hi < lo:
                raise argparse.ArgumentTypeError(
                    f"window {text!r}: reversed range {part.strip()!r}; write it low-high, "
                    f"as {hi}-{lo}"
                )
            out.extend(range(lo, hi + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"window {text!r}: expected SSP_L, SSP_R, DSP, SSP, all, or sample ranges "
            "like 10-37,85-111"
        ) from None
    if len(set(out)) != len(out):
        raise argparse.ArgumentTypeError(f"window {text!r}: a sample appears twice")
    return np.array(sorted(out), dtype=np.int64)


def _int_at_least(minimum: int):
    """An argparse type: an integer ≥ ``minimum``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{value} must be ≥ {minimum}")
        return value

    return parse


_positive_int = _int_at_least(1)
_nonnegative_int = _int_at_least(0)


def _out_path(text: str) -> Path:
    """An output folder: refuses the empty path (``--out "$UNSET"`` would otherwise mean
    the current directory)."""
    if not text.strip():
        raise argparse.ArgumentTypeError(
            "an empty path (an unset variable?); give the results folder to write"
        )
    return Path(text)


def _fraction(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and 0.0 <= value <= 1.0):
        raise argparse.ArgumentTypeError(f"{text} must lie in [0, 1] (a fraction of body weight)")
    return value


def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text} must be finite")
    return value


def _seconds(text: str) -> float:
    value = _finite(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{text} s must be positive")
    return value


# -- the parser ---------------------------------------------------------------------

_MAIN_DESCRIPTION = """\
Human-model-in-the-loop design of the RoboWalk bodyweight-support exoskeleton
(Moosavian et al., RoboWalk: augmented human-robot mathematical modelling for design
optimization). Sagittal-plane model of the user from OpenSim's own files.

commands:
  id        inverse dynamics of the walk with the measured ground forces (OpenSim's ID)
  analyze   what one device design does to the user (paper Figures 13, 15, 19, 20)
  optimize  one optimization strategy (paper Figures 14/16/18, Tables 3-5)
  compare   the intuitive design and all three strategies (paper Table 6, Figures 13-20)
  animate   the device on the person over the window (paper Figure 12a), GIF or MP4
  plot      redraw the figures of a results folder without recomputing
  info      what a model, motion or GRF file holds
  landscape the cost over a grid of two design variables, constraints and optimum marked
  pareto    the trade-off between knee relief, motor torque and sideways push (NSGA-II)
  sensitivity  how a design's numbers move with manufacturing tolerance and with p

Units: m, kg, s, N, N·m; angles in degrees on the command line; motor speed in rpm.
Every command writes one folder (--out, default results/<command>) all or nothing; it
replaces only a results folder robowalk wrote (never the current directory, a folder
above it, a folder holding the inputs, a file, or a folder of yours; see --force).
Exit codes: 0 success, 2 bad input or usage, 130 interrupted (Ctrl-C), 143 terminated
(SIGTERM), 141 output pipe closed."""

_MAIN_EPILOG = """\
examples:
  robowalk compare                       # the paper's Table 6 on the bundled walk
  robowalk id --out results/id           # OpenSim-comparable joint moments
  robowalk analyze --design 0.26,0.72,0.15,50
  robowalk optimize --strategy hmil --particles 200 --seed 1
  robowalk <command> --help              # options of one command"""


def _wrap(text: str, width: int = 90) -> str:
    return textwrap.fill(" ".join(text.split()), width=width)


def _common(parser: argparse.ArgumentParser, command: str) -> None:
    group = parser.add_argument_group("input and output")
    group.add_argument(
        "--model",
        metavar="PATH",
        type=Path,
        default=datasets.DEFAULT_MODEL,
        help="OpenSim model (.osim), read as OpenSim builds it (see --joints); default: "
        "the bundled subject01.osim (gait10dof18musc scaled to the walk's subject, "
        "72.6 kg)",
    )
    if command == "id":
        joints_help = (
            "how the model's joints are read: 'exact' as OpenSim builds them (3D, "
            "spline-coupled knees, any lower-body model: gait2354/2392, Rajagopal, Hamner) "
            "or 'ideal', the paper's planar reduction (ideal knees) (default: exact)"
        )
    else:
        joints_help = (
            "how the model's joints are read: 'exact' as OpenSim builds them (planar or "
            "3D, spline-coupled knees; the device acts on that user, its ground contact "
            "from the dynamics, docs/model.md §16.10) or 'ideal', the paper's planar form "
            "(ideal knees; the sagittal reduction of a 3D model, §16.8); default: exact "
            "for a --model you give, ideal for the bundled paper model"
        )
    group.add_argument("--joints", choices=("exact", "ideal"), default=None, help=joints_help)
    group.add_argument(
        "--motion",
        metavar="PATH",
        type=Path,
        default=datasets.WALK_MOTION,
        help="coordinates over time (.mot/.sto, e.g. OpenSim's IK output; degrees when its "
        "header says inDegrees=yes); default: the bundled subject01 walk "
        "(two gait cycles, 151 frames at 60 Hz)",
    )
    group.add_argument(
        "--grf",
        metavar="PATH",
        default=None,
        help="ground reaction forces as an OpenSim ExternalLoads .xml (its datafile holds "
        "forces in N, points in m); 'none' for none (gait phases then come from the "
        "kinematics); default: the bundled walk's GRF when --motion is the bundled walk, "
        "otherwise none",
    )
    group.add_argument(
        "--lowpass",
        metavar="HZ",
        type=_finite,
        default=6.0,
        help="low-pass cut-off applied to the coordinates before differentiating, in Hz "
        "(OpenSim's InverseDynamicsTool pipeline; ≤ 0: no filter) (default: %(default)s Hz)",
    )
    group.add_argument(
        "--out",
        metavar="DIR",
        type=_out_path,
        default=Path("results") / command,
        help="results folder, written all or nothing; it may replace only a results folder "
        "robowalk wrote (never the current directory, an ancestor of it, a folder holding "
        "the inputs, a file, or a folder of yours) (default: %(default)s)",
    )
    group.add_argument(
        "--force",
        action="store_true",
        help="write into a folder that also holds files robowalk did not write: robowalk's "
        "own files there are replaced, nothing else is deleted or overwritten",
    )
    group.add_argument(
        "-q",
        "--quiet",
        action="store_true",
        default=argparse.SUPPRESS,
        help="no progress bars",
    )


def _device_options(parser: argparse.ArgumentParser) -> argparse._ArgumentGroup:
    group = parser.add_argument_group("device and window")
    group.add_argument(
        "--p",
        metavar="FRACTION",
        type=_fraction,
        default=0.33,
        help="fraction of the user's body weight the seat carries in single support "
        "(the paper's 33%% felt-weight reduction) (default: %(default)s)",
    )
    group.add_argument(
        "--window",
        metavar="WINDOW",
        type=parse_window,
        default=_DefaultWindow("SSP_L"),
        help="samples analysed/optimized: SSP_L (left single support, the paper's), SSP_R, "
        "SSP (both), DSP, all, or sample indices/ranges like 10-37,85-111 "
        "(default: SSP_L; SSP_R when the trial cuts the left one at an end and holds a "
        "complete right one, as the bundled 3D walk does, with a note)",
    )
    group.add_argument(
        "--contact",
        choices=("dynamics", "measured"),
        default="dynamics",
        help="the user's joint moments without the robot: 'dynamics' solves the stance "
        "contact from the dynamics (the paper's way; the pelvis residuals land in the "
        "stance foot, so they differ from 'robowalk id' sample by sample, by up to ~24 N·m "
        "at the bundled walk's stance knee, though the means agree); 'measured' applies "
        "the measured GRF, as 'robowalk id' and OpenSim's InverseDynamicsTool do, and adds "
        "the device's loads through the same per-sample linear map (default: dynamics)",
    )
    return group


def _search_options(parser: argparse.ArgumentParser, weights: bool) -> None:
    group = parser.add_argument_group("search (particle swarm)")
    group.add_argument(
        "--particles",
        metavar="N",
        type=_positive_int,
        default=500,
        help="swarm size (default: %(default)s, the paper's)",
    )
    group.add_argument(
        "--iterations",
        metavar="N",
        type=_positive_int,
        default=80,
        help="PSO iterations for whole-gait and hmil (default: %(default)s, in eight swarms "
        "of an eighth of the particles each, then a polish along the active constraints "
        "from each basin's best)",
    )
    group.add_argument(
        "--iterations-per-sample",
        metavar="N",
        type=_positive_int,
        default=20,
        help="per-sample strategy: iterations at each window sample, the swarm carried "
        "over from the previous sample (default: %(default)s)",
    )
    _seed_and_bounds(group, extended=True)
    if weights:
        _weights_option(group)
    group.add_argument(
        "--extended",
        action="store_true",
        help="also optimize the attachment points: O's offset (o_dx, o_dy, m) in the pelvis "
        "frame and E's offset along the foot (e_dx, m) (docs/model.md §12)",
    )
    group.add_argument(
        "--time-budget",
        metavar="S",
        type=_seconds,
        default=None,
        help="stop each optimization after this many seconds (default: no limit)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The ``robowalk`` argument parser (subcommands id, analyze, optimize, compare).

    Returns
    -------
    argparse.ArgumentParser
        The parser of the whole command line, with its subcommands.
    """
    parser = _Parser(
        prog=PROG,
        description=_MAIN_DESCRIPTION,
        epilog=_MAIN_EPILOG,
        formatter_class=_Formatter,
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {robowalk.__version__}")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bars")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser(
        "id",
        help="inverse dynamics with the measured ground forces",
        formatter_class=_Formatter,
        description=_wrap(
            "Inverse dynamics (RNEA) of the walk with the measured ground reaction "
            "forces, laid out like OpenSim's InverseDynamicsTool: generalized forces in N·m "
            "(rotations) and N (the pelvis translations; the three pelvis entries are the "
            "residuals). Coordinates go through OpenSim's own filter and spline pipeline, so "
            "the numbers are comparable with OpenSim's."
        ),
        epilog="writes:\n"
        "  inverse_dynamics.sto  OpenSim storage, OpenSim's column names "
        "(knee_angle_r_moment, ...)\n"
        "  joint_moments.png     every coordinate over time, single support shaded, "
        "the reference dashed\n"
        "prints the peak |moment| of every coordinate (and the RMS difference to the "
        "reference).",
    )
    _common(p, "id")
    p.add_argument(
        "--reference",
        metavar="PATH",
        default=None,
        help="an OpenSim inverse-dynamics .sto to overlay dashed and compare to, matched by "
        "column name; 'none' for none; default: OpenSim's own result for the bundled walk "
        "when the model, motion and GRF are the bundled ones (computed with the spline "
        "knee: equal to round-off with --joints exact, knee moments differ by up to ~4 N·m "
        "with --joints ideal)",
    )
    p.add_argument(
        "--setup",
        metavar="XML",
        type=Path,
        default=None,
        help="run an OpenSim InverseDynamicsTool setup file as OpenSim does: its model, "
        "coordinates, external loads, time range, cut-off and excluded forces; writes its "
        "output_gen_force_file into --out with OpenSim's columns in OpenSim's order "
        "(instead of --model/--motion/--grf/--lowpass)",
    )

    p = sub.add_parser(
        "analyze",
        help="what one design does to the user",
        formatter_class=_Formatter,
        description=_wrap(
            "Simulates the user and one RoboWalk design together over a window: "
            "motor torque Tm (N·m) and speed (rpm), the disturbing horizontal force Fx (N), "
            "and the user's knee torques (N·m) and bone-on-bone knee forces (N) with and "
            "without the robot."
        ),
        epilog="writes:\n"
        "  analysis.csv, analysis.sto  every per-sample series (SI units; _l/_r columns)\n"
        "  summary.json                the headline numbers\n"
        "  knee_force.png    paper Fig. 13: knee joint force with and without RoboWalk\n"
        "  motor_and_fx.png  paper Figs. 15/17: motor torque Tm and horizontal force Fx\n"
        "  knee_torque.png   paper Fig. 19: knee torque without robot, intuitive, this design\n"
        "  speed_torque.png  paper Fig. 20: |Tm| against |motor speed| in single support",
    )
    _common(p, "analyze")
    group = _device_options(p)
    group.add_argument(
        "--design",
        metavar="L,r,R,THETA",
        type=parse_design,
        default=Design.intuitive(),
        help="the design: L (O to robot knee, m), r (lower link, m), R (rail arc radius, m), "
        "theta_opt (degrees); append o_dx,o_dy,e_dx (m) to move the attachment points "
        "(default: the paper's intuitive design 0.55,0.55,0.20,30)",
    )

    p = sub.add_parser(
        "optimize",
        help="one of the paper's optimization strategies",
        formatter_class=_Formatter,
        description=_wrap(
            "Searches L, r, R (m) and theta_opt (°) with a deterministic particle "
            "swarm under the constraints of docs/model.md §9 (the robot reaches the user, LL₁ ≥ "
            "0.20 m, robot knee ≥ 15° from full extension, stance |Tm| ≥ 8 N·m). Strategies: "
            "hmil (the human model in the loop, J₃: knee torques and motor torques), "
            "whole-gait (J₂: Fx and stance Tm over the window), per-sample (J₁ at each "
            "sample, warm-started; reports the optimum per sample, their mean and a "
            "representative)."
        ),
        epilog="writes:\n"
        "  result.json       best design (m, °), LL₁/LL₂ (m), cost, violation, RMS terms\n"
        "                    (N, N·m), evaluations, wall time, seed, message\n"
        "  history.csv       best cost, violation and design per iteration\n"
        "  optima.csv        per-sample only: the optimum at every window sample\n"
        "  convergence.png   paper Fig. 16 (whole-gait), 18 (hmil), 14 (per-sample)\n"
        "  the best design's analysis, as 'robowalk analyze' writes it",
    )
    _common(p, "optimize")
    p.add_argument(
        "--strategy",
        choices=STRATEGY_NAMES,
        default="hmil",
        help="hmil (strategy 3, J₃), whole-gait (2, J₂) or per-sample (1, J₁) "
        "(default: %(default)s)",
    )
    _device_options(p)
    _search_options(p, weights=True)

    p = sub.add_parser(
        "compare",
        help="the intuitive design and all three strategies (paper Table 6)",
        formatter_class=_Formatter,
        description=_wrap(
            "Runs the intuitive design and the three strategies on the same "
            "augmented model and tabulates them (the paper's Table 6): design (m, °), LL₁/LL₂ "
            "(m), peak |Tm| (N·m) and the motor speed there (rpm), RMS stance Tm (N·m), mean "
            "|knee torque| with and without the robot (N·m), RMS Fx (N), feasibility, time "
            "(s), evaluations. With no options: the bundled walk at the paper's size "
            "(500 particles, 100 iterations, 20 per sample), in seconds."
        ),
        epilog="writes:\n"
        "  table.md, table.csv, comparison.json   the comparison\n"
        "  convergence_per-sample.png  paper Fig. 14\n"
        "  convergence_whole-gait.png  paper Fig. 16\n"
        "  convergence_hmil.png        paper Fig. 18\n"
        "  knee_torque.png             paper Fig. 19, every design\n"
        "  speed_torque.png            paper Fig. 20, every design\n"
        "  <design>/                   each design's analysis (as 'robowalk analyze'), "
        "result.json and history.csv (its figures with --all-figures)\n"
        "  report.html, config.toml    the self-contained report; the options of the run",
    )
    _common(p, "compare")
    _device_options(p)
    _search_options(p, weights=False)
    p.add_argument(
        "--strategies",
        metavar="NAMES",
        default=",".join(("per-sample", "whole-gait", "hmil")),
        help="comma-separated subset of per-sample, whole-gait, hmil (default: %(default)s)",
    )
    _add_animate_parser(sub)
    _add_plot_parser(sub)
    _add_info_parser(sub)
    _landscape_parser(sub)
    _pareto_parser(sub)
    _sensitivity_parser(sub)
    for name, command_parser in sub.choices.items():
        _share_options(command_parser, name)
    _sweep_parser(sub)  # after the loop: its --config is a sweep file, no shared options
    return parser


# -- inputs -------------------------------------------------------------------------


def _same_file(a: str | os.PathLike[str], b: str | os.PathLike[str]) -> bool:
    try:
        return Path(a).resolve() == Path(b).resolve()
    except OSError:
        return False


def _grf_path(args: argparse.Namespace) -> Path | None:
    if args.grf is None:
        return datasets.WALK_GRF if _same_file(args.motion, datasets.WALK_MOTION) else None
    if str(args.grf).lower() == "none":
        return None
    return Path(args.grf)


def _input_files(args: argparse.Namespace) -> list[Path]:
    """Every file the run reads: the model, the motion, the GRF .xml and its data file,
    and the reference .sto (a results folder must not hold any of them)."""
    files = [Path(args.model), Path(args.motion)]
    grf = _grf_path(args)
    if grf is not None:
        files.append(grf)
        with contextlib.suppress(RobowalkError, OSError):
            from robowalk.io.loads import read_external_loads

            files.append(Path(read_external_loads(grf).datafile))
    reference = getattr(args, "reference", None)
    if reference is not None and str(reference).lower() != "none":
        files.append(Path(reference))
    return files


@contextlib.contextmanager
def _results_folder(args: argparse.Namespace) -> Any:
    """The command's results folder (``--out``), checked and written all or nothing."""
    pool = getattr(args, "figure_pool", None) or FigurePool(0)
    with (
        results_directory(args.out, inputs=args.input_files, force=args.force) as tmp,
        pool.drawing(),
    ):
        yield tmp
        _finish_folder(args, tmp, pool.wait())


def _load(
    args: argparse.Namespace,
) -> tuple[robowalk.HumanModel | robowalk.ExactModel, robowalk.Gait, Path | None]:
    # Refuse a dangerous --out before any work is done (and again before writing).
    args.input_files = _input_files(args)
    check_output_folder(args.out, inputs=args.input_files, force=args.force)
    model = _device_model(args.model, args.joints)
    grf = _grf_path(args)
    gait = robowalk.Gait.from_opensim(args.motion, grf, model=model, lowpass_hz=args.lowpass)
    _warn_if_default_model(args)
    if isinstance(getattr(args, "window", None), _DefaultWindow):
        args.window = _default_window(gait)
    return model, gait, grf


def _inputs(args: argparse.Namespace, grf: Path | None) -> dict[str, Any]:
    return {
        "model": str(args.model),
        "motion": str(args.motion),
        "grf": None if grf is None else str(grf),
        "lowpass_hz": args.lowpass,
    }


def _bounds(args: argparse.Namespace) -> dict[str, tuple[float, float]]:
    given = dict(args.bound)
    extended_only = [n for n in given if n in EXTENDED_BOUNDS]
    if extended_only and not args.extended:
        raise ConfigError(
            f"--bound {extended_only[0]}=...: the attachment offsets are only searched "
            "with --extended"
        )
    return given


def _effective_bounds(args: argparse.Namespace) -> dict[str, tuple[float, float]]:
    table = dict(DEFAULT_BOUNDS)
    if args.extended:
        table.update(EXTENDED_BOUNDS)
    table.update(dict(args.bound))
    return table


def _window_text(window: Any) -> str | list[int]:
    return window if isinstance(window, str) else [int(i) for i in window]


def _leg_for(analysis: robowalk.Analysis) -> str | None:
    """The leg whose stance the figures show: left if the window holds left single
    support (the paper's), else right if it holds right single support, else None."""
    phases = set(np.asarray(analysis.phase).tolist())
    if "SSP_L" in phases:
        return "left"
    if "SSP_R" in phases:
        return "right"
    return None


def _speed_torque(plots: Any, analyses: Mapping[str, Any], leg: str | None, path: Path) -> None:
    """Paper Fig. 20, or a note when the window holds no single support (no motor work)."""
    if leg is None:
        if not getattr(plots, "draws", True):
            return
        print(
            f"{PROG}: note: {path.name} not written: the window has no single-support "
            "sample (the motor does no work in double support)",
            file=sys.stderr,
        )
        return
    plots.save(plots.speed_torque(analyses, leg=leg), path)


# -- output helpers -----------------------------------------------------------------


def _headline(a: robowalk.Analysis, indent: str = "  ") -> list[str]:
    s = a.summary()

    def f(v: Any, fmt: str) -> str:
        return "n/a" if v is None or not math.isfinite(v) else format(v, fmt)

    speed = s["speed_at_peak_torque_rpm"]
    at = (
        "(the motor never runs in this window)"
        if speed is None or not math.isfinite(speed)
        else (f"at {f(speed, '.1f')} rpm")
    )
    n, total = s["compared_samples"], s["samples"]
    over = "every window sample" if n == total else f"the same {n} of {total} samples"
    return [
        f"{indent}peak |Tm|          {f(s['peak_motor_torque'], '.1f')} N·m {at}",
        f"{indent}RMS stance Tm      {f(s['rms_motor_torque'], '.1f')} N·m",
        f"{indent}RMS Fx             {f(s['rms_horizontal_force'], '.1f')} N",
        f"{indent}with / without the robot, over {over} (those the robot reaches); "
        f"baseline: contact from the {s['baseline']}"
        + (" (pelvis residuals in the stance foot)" if s["baseline"] == "dynamics" else " GRF"),
        f"{indent}mean |knee torque| left {f(s['mean_knee_torque_left'], '.2f')} N·m with, "
        f"{f(s['mean_knee_torque_left_without'], '.2f')} without; right "
        f"{f(s['mean_knee_torque_right'], '.2f')} with, "
        f"{f(s['mean_knee_torque_right_without'], '.2f')} without",
        f"{indent}mean knee force    left {f(s['mean_knee_force_left'], '.1f')} N with, "
        f"{f(s['mean_knee_force_left_without'], '.1f')} without; right "
        f"{f(s['mean_knee_force_right'], '.1f')} with, "
        f"{f(s['mean_knee_force_right_without'], '.1f')} without",
        f"{indent}samples            {s['reachable_samples']} of {total} reachable, "
        f"{s['feasible_samples']} feasible",
    ]


def _wrote(out: Path) -> None:
    files = sorted(
        p.name + ("/" if p.is_dir() else "")
        for p in Path(out).iterdir()
        if not p.name.startswith(".")
    )
    print(f"wrote {out}{os.sep}: {', '.join(files)}")


def _t(seconds: float) -> str:
    """A time to the millisecond, without a "-0.000"."""
    return f"{round(float(seconds), 3) + 0.0:.3f}"


def _window_line(a: robowalk.Analysis, window: Any) -> str:
    idx = np.asarray(a.window)
    breaks = np.flatnonzero(np.diff(idx) != 1) + 1
    edges = [0, *breaks.tolist(), idx.size]
    spans = ", ".join(
        f"{_t(a.time[lo])}–{_t(a.time[hi - 1])} s" for lo, hi in itertools.pairwise(edges)
    )
    name = window if isinstance(window, str) else "samples"
    return f"window {name}: {idx.size} samples ({spans})"


# -- id -----------------------------------------------------------------------------


def _id_inputs(args: argparse.Namespace) -> tuple[Any, Any, Any, Path | None, str]:
    """The model, gait, result, GRF path and output file name of ``robowalk id``."""
    args.joints = args.joints or "exact"
    if args.setup is not None:
        given = [
            flag
            for flag, value, default in (
                ("--model", args.model, datasets.DEFAULT_MODEL),
                ("--motion", args.motion, datasets.WALK_MOTION),
                ("--grf", args.grf, None),
                ("--lowpass", args.lowpass, 6.0),
            )
            if value != default
        ]
        if given:
            raise ConfigError(
                f"--setup gives the model, motion, loads and cut-off; do not also give "
                f"{', '.join(given)}"
            )
        setup = robowalk.InverseDynamicsSetup.from_xml(args.setup)
        args.model, args.motion = setup.model_file, setup.coordinates_file
        args.grf = "none" if setup.external_loads_file is None else setup.external_loads_file
        args.lowpass = setup.lowpass_hz
        args.input_files = [*_input_files(args), Path(args.setup)]
        check_output_folder(args.out, inputs=args.input_files, force=args.force)
        result = setup.run(joints=args.joints)
        model = (
            robowalk.ExactModel.from_osim(args.model)
            if args.joints == "exact"
            else _planar_model(args.model)
        )
        return model, None, result, setup.external_loads_file, setup.output_gen_force_file
    args.input_files = _input_files(args)
    check_output_folder(args.out, inputs=args.input_files, force=args.force)
    model = (
        robowalk.ExactModel.from_osim(args.model)
        if args.joints == "exact"
        else _planar_model(args.model)
    )
    grf = _grf_path(args)
    gait = robowalk.Gait.from_opensim(args.motion, grf, model=model, lowpass_hz=args.lowpass)
    if grf is None:
        raise ConfigError(
            "robowalk id needs measured ground forces: give --grf PATH (an OpenSim "
            "ExternalLoads .xml)"
        )
    _warn_if_default_model(args)
    result = robowalk.inverse_dynamics(model, gait)
    if isinstance(model, robowalk.ExactModel) and model.spec.output_order:
        result = result.in_order(model.spec.output_order)
    return model, gait, result, grf, "inverse_dynamics.sto"


def _planar_model(path: Path) -> robowalk.HumanModel:
    """The paper's planar model of a file (:func:`robowalk.id_setup.planar_model`), with
    a note when it is a 3D model's sagittal reduction."""
    from robowalk.id_setup import planar_model  # the 3D reader, imported on use

    model, exact = planar_model(path)
    if exact is not None:
        print(
            f"{PROG}: note: {Path(path).name} is a 3D model: using its sagittal reduction "
            f"({model.dof} coordinates; the other {exact.dof - model.dof} "
            "frozen at 0; docs/model.md §16.8)",
            file=sys.stderr,
        )
    return model


def _device_model(path: Path, joints: str | None) -> robowalk.HumanModel | robowalk.ExactModel:
    """The user the device acts on: the file read exactly (``joints`` ``"exact"``, the
    default for any file but the bundled paper model), the device on that user
    (docs/model.md §16.10, with a note); or its planar reduction (``"ideal"``, the
    default for the bundled model)."""
    if joints is None:
        joints = "ideal" if _same_file(path, datasets.DEFAULT_MODEL) else "exact"
    if joints == "ideal":
        return _planar_model(path)
    model = robowalk.ExactModel.from_osim(path)
    print(
        f"{PROG}: note: {Path(path).name} read with its exact joints ({model.dof} "
        "coordinates): the device acts on this user, its ground contact from the "
        "dynamics (docs/model.md §16.10; --joints ideal for the paper's planar form)",
        file=sys.stderr,
    )
    return model


def _warn_if_default_model(args: argparse.Namespace) -> None:
    """A motion that is not the bundled walk, read with the bundled model: say so."""
    if _same_file(args.model, datasets.DEFAULT_MODEL) and not _same_file(
        args.motion, datasets.WALK_MOTION
    ):
        print(
            f"{PROG}: warning: no --model given: reading {Path(args.motion).name} with the "
            "bundled subject01 model (72.6 kg); give --model PATH for your subject's model",
            file=sys.stderr,
        )


def _cmd_id(args: argparse.Namespace) -> int:
    plots = _figure_writer(args)

    model, gait, result, grf, out_name = _id_inputs(args)
    reference, ref_label = _reference(args, grf)
    fig = plots.joint_moments(
        result, reference, model, gait=gait, reference_label=ref_label or "reference"
    )
    with _results_folder(args) as tmp:
        result.save_sto(tmp / out_name)
        plots.save(fig, tmp / "joint_moments.png")
    print(
        f"inverse dynamics of {model.name} ({model.total_mass:.2f} kg, {args.joints} joints), "
        f"{result.time.size} samples, {_t(result.time[0])}–{_t(result.time[-1])} s, "
        f"{'measured ground forces' if result.loads == 'measured' else 'no external loads'}"
    )
    head = f"  {'column':<26} {'peak |τ|':>12} {'at':>9}"
    if reference is not None:
        head += f"   RMS difference to {ref_label or 'reference'}"
    print(head)
    for j, label in enumerate(result.labels):
        unit = "N" if label.endswith("_force") else "N·m"
        k = int(np.argmax(np.abs(result.tau[:, j])))
        line = f"  {label:<26} {abs(result.tau[k, j]):8.1f} {unit:<3} {result.time[k]:7.3f} s"
        if reference is not None:
            diff = _rms_difference(result.time, result.tau[:, j], reference, label)
            line += "   " + ("n/a" if diff is None else f"{diff:8.2f} {unit}")
        print(line)
    _wrote(args.out)
    return 0


def _reference(args: argparse.Namespace, grf: Path | None) -> tuple[Any, str | None]:
    ref = args.reference
    if ref is not None and str(ref).lower() == "none":
        return None, None
    if ref is None:
        bundled = (
            _same_file(args.model, datasets.DEFAULT_MODEL)
            and _same_file(args.motion, datasets.WALK_MOTION)
            and grf is not None
            and _same_file(grf, datasets.WALK_GRF)
        )
        if not bundled:
            return None, None
        return read_storage(datasets.WALK_ID_REFERENCE), _BUNDLED_REFERENCE_LABEL
    return read_storage(ref), Path(ref).name


def _rms_difference(
    time_: np.ndarray, values: np.ndarray, reference: Any, label: str
) -> float | None:
    if not reference.has(label):
        return None
    t_ref = np.asarray(reference.time)
    y_ref = np.asarray(reference.column(label))
    inside = (time_ >= t_ref[0] - 1e-9) & (time_ <= t_ref[-1] + 1e-9)
    if not inside.any():
        return None
    y = np.interp(time_[inside], t_ref, y_ref)
    return float(np.sqrt(np.mean((values[inside] - y) ** 2)))


# -- analyze ------------------------------------------------------------------------


def _design_label(design: Design) -> str:
    return f"design {design.L:.2f}, {design.r:.2f}, {design.R:.2f} m, {design.theta_opt_deg:.0f}°"


def _write_design_figures(
    plots: Any,
    folder: Path,
    analysis: robowalk.Analysis,
    intuitive: robowalk.Analysis | None,
    name: str,
    leg: str | None,
    motor_title: str | None = None,
) -> None:
    plots.save(plots.knee_force(analysis), folder / "knee_force.png")
    plots.save(
        plots.motor_and_horizontal_force(analysis, title=motor_title), folder / "motor_and_fx.png"
    )
    analyses = {name: analysis} if intuitive is None else {"intuitive": intuitive, name: analysis}
    plots.save(plots.knee_torque(analyses, leg=leg or "left"), folder / "knee_torque.png")
    _speed_torque(plots, analyses, leg, folder / "speed_torque.png")


def _cmd_analyze(args: argparse.Namespace) -> int:
    plots = _figure_writer(args)

    model, gait, _grf = _load(args)
    aug = robowalk.AugmentedModel(model, gait, args.p, contact=args.contact)
    design: Design = args.design
    analysis = robowalk.analyze(aug, design=design, window=args.window)
    is_intuitive = design == Design.intuitive()
    intuitive = None if is_intuitive else robowalk.analyze(aug, window=args.window)
    name = "intuitive" if is_intuitive else _design_label(design)
    leg = _leg_for(analysis)
    with _results_folder(args) as tmp:
        analysis.write_files(tmp)
        _write_design_figures(plots, tmp, analysis, intuitive, name, leg)
    print(f"design {design}  (LL₁ {design.LL1:.3f} m, LL₂ {design.LL2:.3f} m)")
    print(_window_line(analysis, args.window) + f", p = {args.p:g}")
    print("\n".join(_headline(analysis)))
    _wrote(args.out)
    return 0


# -- optimize -----------------------------------------------------------------------


def _settings(args: argparse.Namespace, grf: Path | None, **extra: Any) -> dict[str, Any]:
    """The run's settings as the user gave them, for ``result.json``/``comparison.json``."""
    return {
        "particles": args.particles,
        "iterations": args.iterations,
        "iterations_per_sample": args.iterations_per_sample,
        "seed": args.seed,
        "p": args.p,
        "window": _window_text(args.window),
        "bounds": _effective_bounds(args),
        "extended": args.extended,
        "time_budget_s": args.time_budget,
        "contact": args.contact,
        **extra,
        "inputs": _inputs(args, grf),
    }


def _motor_title(strategy: str, design: Design) -> str:
    fig = _FIGURES[strategy][1]
    what = _STRATEGY_LONG[strategy]
    paper = f" (paper Fig. {fig})" if fig in ("15", "17") else ""
    return f"Motor torque and horizontal force, {what}{paper}\n{design}"


def _check_weights(args: argparse.Namespace) -> None:
    """``--weights`` must give exactly the strategy's weights, not all zero."""
    if args.weights is None:
        return
    from robowalk.augmented import cost_spec
    from robowalk.optimize import STRATEGIES

    try:
        cost_spec(STRATEGIES[args.strategy], args.weights)
    except ConfigError as e:
        raise _UsageError(f"argument --weights: {e} (see '{PROG} optimize --help')") from None


def _cmd_optimize(args: argparse.Namespace) -> int:
    plots = _figure_writer(args)

    _check_weights(args)
    bounds = _bounds(args)
    model, gait, grf = _load(args)
    aug = robowalk.AugmentedModel(model, gait, args.p, contact=args.contact)
    result = robowalk.optimize(
        aug,
        strategy=args.strategy,
        particles=args.particles,
        iterations=args.iterations,
        seed=args.seed,
        bounds=bounds or None,
        weights=args.weights,
        window=args.window,
        progress=not args.quiet,
        iterations_per_sample=args.iterations_per_sample,
        extended=args.extended,
        time_budget=args.time_budget,
    )
    intuitive = robowalk.analyze(aug, window=args.window, require_reachable=False)
    settings = _settings(args, grf, strategy=args.strategy, weights=args.weights)
    leg = _leg_for(result.analysis)
    with _results_folder(args) as tmp:
        write_result_files(tmp, result, settings)
        plots.save(
            plots.convergence(result, bounds=_effective_bounds(args)), tmp / "convergence.png"
        )
        _write_design_figures(
            plots,
            tmp,
            result.analysis,
            intuitive,
            args.strategy,
            leg,
            motor_title=_motor_title(args.strategy, result.x),
        )
    _print_result(result)
    _wrote(args.out)
    return 0


def _print_result(result: robowalk.OptimizeResult) -> None:
    x = result.x
    print(f"{_STRATEGY_LONG[result.strategy]}: {result.message}")
    print(f"  best design  {x}  (LL₁ {x.LL1:.3f} m, LL₂ {x.LL2:.3f} m)")
    print(f"  cost {result.fun:.6g}, violation {result.violation:.3g}")
    terms = ", ".join(
        f"{k.removeprefix('rms_')} {v:.2f}" for k, v in result.terms.items() if math.isfinite(v)
    )
    print(f"  RMS terms    {terms} (N, N·m)")
    print(
        f"  {result.nfev} evaluations, {result.nit} iterations, {result.wall_time:.3f} s, "
        f"seed {result.seed}"
    )
    ps = result.per_sample
    if ps is not None:
        rep = int(ps.representative)
        state = "feasible" if ps.mean_violation == 0 else f"violation {ps.mean_violation:.3g}"
        print(
            f"  representative: window sample {rep} (t = {result.analysis.time[rep]:.3f} s); "
            f"mean of the optima {ps.mean} ({state})"
        )
    print("\n".join(_headline(result.analysis)))


# -- compare ------------------------------------------------------------------------


def _strategies(text: str) -> tuple[str, ...]:
    names = tuple(s.strip() for s in text.split(",") if s.strip())
    unknown = [s for s in names if s not in STRATEGY_NAMES]
    if unknown or not names:
        raise ConfigError(
            f"--strategies {text!r}: expected a comma-separated subset of "
            "per-sample, whole-gait, hmil"
        )
    return names


def _cmd_compare(args: argparse.Namespace) -> int:
    plots = _figure_writer(args)

    start = time.perf_counter()
    strategies = _strategies(args.strategies)
    bounds = _bounds(args)
    model, gait, grf = _load(args)
    extra: dict[str, Any] = {}
    if bounds:
        extra["bounds"] = bounds
    if args.extended:
        extra["extended"] = True
    if args.time_budget is not None:
        extra["time_budget"] = args.time_budget
    with _results_folder(args) as tmp:

        def convergence(name: str, result: robowalk.OptimizeResult) -> None:
            # drawn while the next strategy runs (the summary figures every run draws)
            fig = plots.convergence(result, bounds=_effective_bounds(args))
            plots.save(fig, tmp / f"convergence_{name}.png")

        comparison = robowalk.compare(
            model,
            gait,
            particles=args.particles,
            iterations=args.iterations,
            seed=args.seed,
            p=args.p,
            window=args.window,
            progress=not args.quiet,
            iterations_per_sample=args.iterations_per_sample,
            strategies=strategies,
            contact=args.contact,
            on_result=convergence,
            **extra,
        )
        leg = _leg_for(comparison.intuitive)
        settings = _settings(args, grf, strategies=list(strategies))
        analyses = {"intuitive": comparison.intuitive}
        analyses.update({name: r.analysis for name, r in comparison.results.items()})
        markdown = comparison.to_markdown()
        args.report_tables = [_table6(comparison)]
        args.report_timings = {
            f"optimization, {name}": r.wall_time for name, r in comparison.results.items()
        }
        _write_comparison(plots, tmp, comparison, analyses, leg, settings, args)
        write_json(
            tmp / "comparison.json",
            {
                "rows": comparison.rows,
                "results": {
                    name: result_dict(r, settings) for name, r in comparison.results.items()
                },
                "intuitive": comparison.intuitive.summary(),
                "settings": settings,
                "total_time_s": time.perf_counter() - start,
                "robowalk_version": robowalk.__version__,
            },
        )
    total = time.perf_counter() - start
    print(markdown, end="")
    optimizer_time = sum(r.wall_time for r in comparison.results.values())
    print(
        f"\ntotal time {total:.2f} s (optimizers {optimizer_time:.2f} s; {args.particles} "
        f"particles, {args.iterations} iterations, {args.iterations_per_sample} per sample, "
        f"seed {args.seed})"
    )
    _wrote(args.out)
    return 0


def _write_comparison(
    plots: Any,
    tmp: Path,
    comparison: robowalk.Comparison,
    analyses: Mapping[str, robowalk.Analysis],
    leg: str | None,
    settings: Mapping[str, Any],
    args: argparse.Namespace,
) -> None:
    """The comparison's tables, figures and one folder per design (as ``analyze`` and
    ``optimize`` write them)."""
    atomic_write_text(tmp / "table.md", comparison.to_markdown())
    atomic_write_text(tmp / "table.csv", comparison.to_csv())
    # the summary figures first (the convergence figures were handed over as each
    # strategy ended)
    plots.save(plots.knee_torque(analyses, leg=leg or "left"), tmp / "knee_torque.png")
    _speed_torque(plots, analyses, leg, tmp / "speed_torque.png")
    # per-design figures only with --all-figures ('robowalk plot DIR' draws them later)
    design_plots = plots if args.all_figures else _figure_writer(args, draw=False)
    intuitive_dir = tmp / "intuitive"
    intuitive_dir.mkdir()
    comparison.intuitive.write_files(intuitive_dir)
    _write_design_figures(
        design_plots,
        intuitive_dir,
        comparison.intuitive,
        None,
        "intuitive",
        leg,
        motor_title="Motor torque and horizontal force, intuitive design\n"
        f"{comparison.intuitive.design}",
    )
    for name, result in comparison.results.items():
        folder = tmp / name
        folder.mkdir()
        write_result_files(folder, result, settings)
        _write_design_figures(
            design_plots,
            folder,
            result.analysis,
            comparison.intuitive,
            name,
            leg,
            motor_title=_motor_title(name, result.x),
        )


# -- animate ------------------------------------------------------------------------


def _add_animate_parser(sub: Any) -> None:
    """``robowalk animate``: the options of ``analyze`` plus the animation's."""
    p = sub.add_parser(
        "animate",
        help="the window as an animation of the user and the device",
        formatter_class=_Formatter,
        description=_wrap(
            "Animates one design over the window: the user's segments and both robot "
            "legs (rods, rail arc and rollers, lower link, knee motor) at each sample, the "
            "forces on the user at O and E, beside the motor-torque and knee-torque traces "
            "with a moving time cursor. One frame per window sample."
        ),
        epilog="writes:\n"
        "  animation.gif (or .mp4)  the animation\n"
        "  stick_figure.png         paper Fig. 12a: five poses across the window\n"
        "MP4 needs the 'video' extra: pip install 'robowalk[video]' (imageio-ffmpeg).",
    )
    _common(p, "animate")
    group = _device_options(p)
    # --design exactly as 'robowalk analyze' defines it
    design = next(a for a in sub.choices["analyze"]._actions if "--design" in a.option_strings)
    group.add_argument(
        *design.option_strings,
        metavar=design.metavar,
        type=design.type,
        default=design.default,
        help=design.help,
    )
    group = p.add_argument_group("animation")
    group.add_argument(
        "--format",
        choices=("gif", "mp4"),
        default="gif",
        help="GIF (Pillow) or MP4 (H.264, needs the 'video' extra) (default: %(default)s)",
    )
    group.add_argument(
        "--fps",
        metavar="N",
        type=_frame_rate,
        default=20.0,
        help="frames per second (0.5-120); the bundled walk is sampled at 60 Hz "
        "(default: %(default)s)",
    )


def _frame_rate(text: str) -> float:
    value = _finite(text)
    if not 0.5 <= value <= 120.0:
        raise argparse.ArgumentTypeError(f"{text} frames per second: expected 0.5 to 120")
    return value


def _cmd_animate(args: argparse.Namespace) -> int:
    import robowalk.figures as figures
    import robowalk.plots as plots

    figures._animation_format(Path(f"animation.{args.format}"), args.format)
    if args.format == "mp4":
        figures._writer("mp4", args.fps)  # a missing encoder is reported before any work
    model, gait, _grf = _load(args)
    aug = robowalk.AugmentedModel(model, gait, args.p, contact=args.contact)
    analysis = robowalk.analyze(aug, design=args.design, window=args.window)
    name = f"animation.{args.format}"
    with _results_folder(args) as tmp:
        figures.animate(analysis, tmp / name, aug, format=args.format, fps=args.fps)
        plots.save(figures.stick_figure(analysis, aug), tmp / "stick_figure.png")
    n = int(analysis.window.size)
    print(f"design {args.design}")
    print(_window_line(analysis, args.window) + f", p = {args.p:g}")
    print(f"  {n} frames at {args.fps:g} fps ({n / args.fps:.2f} s)")
    _wrote(args.out)
    return 0


# -- trade-offs: landscape, pareto, sensitivity -------------------------------------


def _resolution_arg(text: str) -> tuple[int, int]:
    """``N`` or ``NX,NY`` grid points (each ≥ 2)."""
    try:
        values = [int(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected N or NX,NY (integers)") from None
    if len(values) == 1:
        values *= 2
    if len(values) != 2 or min(values) < 2:
        raise argparse.ArgumentTypeError(f"{text!r}: expected N or NX,NY, each ≥ 2")
    return values[0], values[1]


def _tradeoff_search_options(parser: argparse.ArgumentParser, particles: int) -> Any:
    """--particles, --iterations, --seed, --bound, --weights of the trade-off commands."""
    group = parser.add_argument_group("search")
    group.add_argument(
        "--particles",
        metavar="N",
        type=_positive_int,
        default=particles,
        help="swarm (or population) size (default: %(default)s)",
    )
    group.add_argument(
        "--iterations",
        metavar="N",
        type=_positive_int,
        default=100,
        help="PSO iterations (or generations) (default: %(default)s)",
    )
    _seed_and_bounds(group)
    return group


def _seed_and_bounds(group: Any, extended: bool = False) -> None:
    """--seed and --bound (every command that searches)."""
    group.add_argument(
        "--seed",
        metavar="N",
        type=_nonnegative_int,
        default=0,
        help="random seed; the same seed gives the same result on any number of threads "
        "(default: %(default)s)",
    )
    group.add_argument(
        "--bound",
        metavar="NAME=LO,HI",
        type=parse_bound,
        action="append",
        default=[],
        help="override one variable's search range (repeatable): L, r, R in m "
        "(defaults 0.25-0.65, 0.25-0.75, 0.15-0.55), theta_opt_deg in degrees (10-50)"
        + ("; with --extended also o_dx, o_dy (±0.10 m), e_dx (-0.05-0.15 m)" if extended else ""),
    )


def _weights_option(group: Any) -> None:
    """--weights, in the paper's order (every command with a weighted cost)."""
    group.add_argument(
        "--weights",
        metavar="W1,W2,...",
        type=parse_weights,
        default=None,
        help="cost weights in the paper's order: whole-gait/per-sample J = w1 Fx² + "
        "w2 Tm,stance² (default 1,1); hmil J₃ = w1 (τ²knee,R + τ²knee,L) + w2 Tm,L² + "
        "w3 Tm,R² + w4 Fx² (default 1,1,1,0); forces in N, torques in N·m",
    )


def _landscape_parser(sub: Any) -> None:
    p = sub.add_parser(
        "landscape",
        help="the cost over a grid of two design variables",
        formatter_class=_Formatter,
        description=_wrap(
            "Scores a dense grid of two design variables with the batch evaluator, the other "
            "two held at the strategy's optimum (one PSO run) or at --fixed: the cost (J₃ for "
            "hmil, J₂ otherwise), the violation split by constraint, the constraint "
            "boundaries (reach, LL₁, |θ₂|, stance |Tm|) and the optimum."
        ),
        epilog="writes:\n"
        "  landscape.png   log₁₀ cost, infeasible region hatched, boundaries, optimum (star)\n"
        "  landscape.csv   one row per cell: both variables, cost, violation (and per\n"
        "                  constraint), LL₁, reach margins\n"
        "  landscape.npz   the same grids as arrays; landscape.json the summary\n"
        "  profile.csv     with --optimize-cells: the per-cell optimum of a coarse grid",
    )
    _common(p, "landscape")
    p.add_argument("--x", default="L", help="variable on the x axis (default: %(default)s)")
    p.add_argument("--y", default="r", help="variable on the y axis (default: %(default)s)")
    p.add_argument(
        "--resolution",
        metavar="N[,NY]",
        type=_resolution_arg,
        default=(201, 201),
        help="grid points along x and y (default: 201)",
    )
    p.add_argument(
        "--strategy",
        choices=STRATEGY_NAMES,
        default="hmil",
        help="whose cost: hmil (J₃) or whole-gait/per-sample (J₂) (default: %(default)s)",
    )
    p.add_argument(
        "--fixed",
        metavar="L,r,R,THETA",
        type=parse_design,
        default=None,
        help="hold the other two variables at this design (default: the strategy's optimum)",
    )
    p.add_argument(
        "--optimize-cells",
        action="store_true",
        help="also a coarse 21×21 grid with the other two variables optimized per cell "
        "(over a 15×15 grid of them)",
    )
    _device_options(p)
    _weights_option(_tradeoff_search_options(p, particles=500))


def _cmd_landscape(args: argparse.Namespace) -> int:
    from robowalk.landscape import landscape

    _check_weights(args)
    model, gait, grf = _load(args)
    aug = robowalk.AugmentedModel(model, gait, args.p, contact=args.contact)
    land = landscape(
        aug,
        x=args.x,
        y=args.y,
        resolution=args.resolution,
        fixed=args.fixed,
        strategy=args.strategy,
        window=args.window,
        bounds=dict(args.bound) or None,
        weights=args.weights,
        particles=args.particles,
        iterations=args.iterations,
        seed=args.seed,
        optimize_cells=args.optimize_cells,
    )
    with _results_folder(args) as tmp:
        land.write_files(tmp, {"inputs": _inputs(args, grf)})
    s = land.summary()
    print(
        f"landscape {land.x} × {land.y}: {s['resolution'][0]}×{s['resolution'][1]} cells, "
        f"{land.evaluations} designs in {land.evaluation_time:.3f} s "
        f"({land.designs_per_second:.3g} designs/s); {100 * s['feasible_fraction']:.1f}% feasible"
    )
    print(f"  other variables fixed at {land.fixed}")
    if land.optimum is not None:
        print(f"  optimum ({land.strategy}) cost {land.optimum_cost:.6g}: {land.optimum}")
    best = s["best_cell"]
    if best is None:
        print("  no feasible cell")
    else:
        print(f"  best feasible cell cost {best['cost']:.6g} (±{best['cost_step']:.3g} per cell)")
    _wrote(args.out)
    return 0


# -- plot ---------------------------------------------------------------------------


def _add_plot_parser(sub: Any) -> None:
    """``robowalk plot DIR``: redraws a results folder's figures from its files."""
    p = sub.add_parser(
        "plot",
        help="redraw the figures of a results folder from its files",
        formatter_class=_Formatter,
        description=_wrap(
            "Redraws the figures of a results folder that robowalk analyze, optimize or "
            "compare wrote, from the files in it (analysis.csv, summary.json, result.json, "
            "history.csv, optima.csv), without recomputing anything. Only the figure files "
            "robowalk's manifest lists are replaced, each atomically; nothing else in the "
            "folder changes. A figure that showed the intuitive design beside another "
            "(knee_torque.png, speed_torque.png of analyze and optimize) is redrawn without "
            "it unless the folder holds the intuitive design's analysis (compare's do)."
        ),
    )
    p.add_argument("dir", metavar="DIR", type=_out_path, help="the results folder")
    p.add_argument("-q", "--quiet", action="store_true", default=argparse.SUPPRESS)


class _ManifestPlots:
    """:mod:`robowalk.plots` whose ``save`` replaces only the figures robowalk wrote in
    ``root`` (its manifest's files); other figures are closed unsaved."""

    def __init__(self, root: Path, ours: set[str]) -> None:
        import robowalk.plots as plots

        self._plots = plots
        self.root = root
        self.ours = ours
        self.written: list[str] = []

    def __getattr__(self, name: str) -> Any:
        return getattr(self._plots, name)

    def save(self, fig: Any, path: Path) -> None:
        name = Path(path).relative_to(self.root).as_posix()
        if name in self.ours and name.endswith(".png"):
            self._plots.save(fig, path)
            self.written.append(name)
        else:
            import matplotlib.pyplot as plt

            plt.close(fig)


def _results_files(folder: Path) -> set[str]:
    """The files robowalk wrote in ``folder``; refuses any other folder."""
    from robowalk.errors import OutputPathError
    from robowalk.io.atomic import _robowalk_files

    if folder.is_symlink() or not folder.is_dir():
        what = "does not exist" if not folder.exists() else "is not a folder"
        raise OutputPathError(folder, f"{what}; give a results folder robowalk wrote")
    ours = _robowalk_files(folder)
    if ours is None:
        raise OutputPathError(
            folder,
            "is not a robowalk results folder (it has no .robowalk-results.json manifest and "
            "is not a folder of an earlier robowalk version); robowalk plot redraws only "
            "folders that robowalk analyze, optimize or compare wrote",
        )
    return ours


def _redraw_design(
    plots: _ManifestPlots, folder: Path, intuitive: Any, name: str | None
) -> tuple[Any, Any]:
    """Redraws one analyze/optimize folder's figures; returns (analysis, result or None)."""
    import robowalk.figures as figures

    result = figures.read_result(folder) if (folder / "result.json").is_file() else None
    analysis = result.analysis if result is not None else figures.read_analysis(folder)
    if result is not None:
        label = name or result.strategy
        plots.save(
            plots.convergence(result, bounds=result.bounds or None), folder / "convergence.png"
        )
        title = _motor_title(result.strategy, result.x) if result.strategy in _FIGURES else None
    else:
        is_intuitive = analysis.design == Design.intuitive()
        label = name or ("intuitive" if is_intuitive else _design_label(analysis.design))
        title = None
        if name == "intuitive":
            title = f"Motor torque and horizontal force, intuitive design\n{analysis.design}"
    if intuitive is analysis:
        intuitive = None
    _write_design_figures(plots, folder, analysis, intuitive, label, _leg_for(analysis), title)
    return analysis, result


def _compared_strategies(folder: Path) -> list[str]:
    """The strategies of a compare folder in the order it ran them (comparison.json)."""
    import json

    try:
        results = json.loads((folder / "comparison.json").read_text(encoding="utf-8"))["results"]
        names = [n for n in results if n in STRATEGY_NAMES]
    except (OSError, ValueError, KeyError, TypeError):
        names = []
    return names + [n for n in ("per-sample", "whole-gait", "hmil") if n not in names]


def _cmd_plot(args: argparse.Namespace) -> int:
    folder = Path(args.dir)
    ours = _results_files(folder)
    plots = _ManifestPlots(folder, ours)
    notes: list[str] = []
    if "inverse_dynamics.sto" in ours or not ({"summary.json", "table.csv"} & ours):
        raise ConfigError(
            f"{folder}: robowalk plot redraws the folders of analyze, optimize and compare; "
            "this one holds no analysis (for 'robowalk id' and 'animate' run the command again)"
        )
    if "table.csv" in ours:  # compare
        analyses: dict[str, Any] = {}
        intuitive = None
        if "intuitive/summary.json" in ours:
            intuitive, _ = _redraw_design(plots, folder / "intuitive", None, "intuitive")
            analyses["intuitive"] = intuitive
        for name in _compared_strategies(folder):
            if f"{name}/result.json" in ours:
                analysis, result = _redraw_design(plots, folder / name, intuitive, name)
                analyses[name] = analysis
                fig = plots.convergence(result, bounds=result.bounds or None)
                plots.save(fig, folder / f"convergence_{name}.png")
        if analyses:
            leg = _leg_for(next(iter(analyses.values())))
            plots.save(plots.knee_torque(analyses, leg=leg or "left"), folder / "knee_torque.png")
            _speed_torque(plots, analyses, leg, folder / "speed_torque.png")
    else:
        analysis, result = _redraw_design(plots, folder, None, None)
        if analysis.design != Design.intuitive():
            notes.append(
                "knee_torque.png and speed_torque.png are redrawn without the intuitive design "
                "(the folder does not hold its analysis)"
            )
    if not plots.written:
        raise ConfigError(f"{folder}: no figure of robowalk's to redraw")
    print(
        f"redrew {len(plots.written)} figures from the files of {folder}: "
        + ", ".join(plots.written)
    )
    for note in notes:
        print(f"{PROG}: note: {note}", file=sys.stderr)
    return 0


# -- info ---------------------------------------------------------------------------

#: Vertical force (N) above which a foot counts as loaded (Gait.from_opensim's default).
_CONTACT_THRESHOLD = 20.0
#: Standard gravity (m/s²): the GRF's body weight is its mean vertical force over g.
_STANDARD_GRAVITY = 9.80665


def _add_info_parser(sub: Any) -> None:
    """``robowalk info FILE``: what a model, motion or GRF file holds."""
    p = sub.add_parser(
        "info",
        help="what a model, motion or GRF file holds",
        formatter_class=_Formatter,
        description=_wrap(
            "Says what an OpenSim file holds and what robowalk makes of it. A model "
            "(.osim): its mass and weight, bodies, joints and coordinates as robowalk's "
            "planar reader keeps them and what it simplified, or why the reader refuses the "
            "file. A motion (.mot/.sto): its columns, samples, rate and time range, which of "
            "the model's coordinates it holds, and the gait phases (from --grf if given, else "
            "from the kinematics). Ground reaction forces (an ExternalLoads .xml, or its .mot "
            "data): the forces, their samples, rate and time range, each foot's contact "
            "periods, the phases, and the body weight (the mean vertical force over whole "
            "gait cycles, divided by g)."
        ),
        epilog="exit codes: 0 the file is usable, 2 it is not (the reason is printed).",
    )
    p.add_argument("file", metavar="FILE", type=Path, help="a .osim, .mot, .sto or .xml file")
    p.add_argument(
        "--model",
        metavar="PATH",
        type=Path,
        default=datasets.DEFAULT_MODEL,
        help="the model whose coordinates a motion is matched against (default: the bundled "
        "subject01.osim)",
    )
    p.add_argument(
        "--grf",
        metavar="PATH",
        type=Path,
        default=None,
        help="with a motion: its ExternalLoads .xml, for the phases",
    )
    p.add_argument("--json", action="store_true", help="machine-readable output (JSON)")
    p.add_argument("-q", "--quiet", action="store_true", default=argparse.SUPPRESS)


def _time_info(time_: np.ndarray) -> dict[str, Any]:
    span = float(time_[-1] - time_[0]) if time_.size > 1 else 0.0
    rate = (time_.size - 1) / span if span > 0 else None
    return {
        "samples": int(time_.size),
        "rate_hz": rate,
        "start_s": float(time_[0]) if time_.size else None,
        "end_s": float(time_[-1]) if time_.size else None,
    }


def _spans(time_: np.ndarray, mask: np.ndarray) -> list[list[float]]:
    """The time spans ``[start, end]`` (s) of the runs where ``mask`` holds."""
    padded = np.concatenate(([False], np.asarray(mask, bool), [False]))
    edges = np.flatnonzero(np.diff(padded.astype(int)))
    return [
        [float(time_[a]), float(time_[b - 1])] for a, b in zip(edges[::2], edges[1::2], strict=True)
    ]


def _phase_info(time_: np.ndarray, phase: np.ndarray, source: str) -> dict[str, Any]:
    return {
        "from": source,
        "samples": {p: int(np.sum(phase == p)) for p in PHASES},
        "periods": {p: _spans(time_, phase == p) for p in PHASES if np.any(phase == p)},
    }


def _body_weight(
    time_: np.ndarray, vertical: np.ndarray, loaded: Sequence[np.ndarray]
) -> dict[str, Any]:
    """Mean total vertical force over whole gait cycles (heel strike to heel strike of the
    same foot, the foot whose cycles span longest), divided by g."""
    strikes = np.array([], dtype=int)
    for foot in loaded:  # the foot whose whole cycles span the longest time
        found = np.flatnonzero(np.diff(foot.astype(int)) == 1) + 1
        if found.size >= 2 and (strikes.size < 2 or np.ptp(time_[found]) > np.ptp(time_[strikes])):
            strikes = found
    if strikes.size < 2:
        return {
            "body_weight_N": None,
            "note": "fewer than two heel strikes of the same foot: no whole gait cycle",
        }
    a, b = int(strikes[0]), int(strikes[-1])
    t = time_[a : b + 1]
    f = vertical[a : b + 1]
    mean = float(np.trapezoid(f, t) / (t[-1] - t[0])) if t[-1] > t[0] else float(np.mean(f))
    return {
        "body_weight_N": mean,
        "mass_kg": mean / _STANDARD_GRAVITY,
        "cycles": int(strikes.size - 1),
        "over_s": [float(time_[a]), float(time_[b])],
    }


def _force_sets(labels: Sequence[str]) -> list[str]:
    """The force prefixes of a GRF storage (``ground_force_v`` of ``ground_force_vx``...)."""
    out = []
    for label in labels:
        if label.endswith("vx") and "force" in label:
            prefix = label[:-1]
            if f"{prefix}y" in labels:
                out.append(prefix)
    return out


def _grf_info(storage: Any, sides: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Ground forces of a storage: per force set its contact periods; phases and body
    weight. ``sides`` maps force prefixes to 'left'/'right' (from an ExternalLoads)."""
    time_ = np.asarray(storage.time, dtype=float)
    prefixes = _force_sets(storage.labels)
    if not prefixes:
        raise ConfigError(
            f"{storage.path}: no force columns (*force*_vx, _vy); not ground reaction forces"
        )
    vertical = {p: np.asarray(storage.column(f"{p}y"), dtype=float) for p in prefixes}
    loaded = {p: v > _CONTACT_THRESHOLD for p, v in vertical.items()}
    forces = {
        p: {
            "side": (sides or {}).get(p),
            "peak_vertical_N": float(np.max(vertical[p])),
            "contact": _spans(time_, loaded[p]),
        }
        for p in prefixes
    }
    out: dict[str, Any] = {**_time_info(time_), "forces": forces}
    total = np.sum(list(vertical.values()), axis=0)
    out["weight"] = _body_weight(time_, total, list(loaded.values()))
    if sides and {"left", "right"} <= set(sides.values()):
        by_side = {v: k for k, v in sides.items()}
        from robowalk.gait import phases_from_contact

        phase = phases_from_contact(loaded[by_side["left"]], loaded[by_side["right"]])
        out["phases"] = _phase_info(
            time_, phase, f"the GRF (vertical force > {_CONTACT_THRESHOLD:g} N)"
        )
    return out


def _loads_info(path: Path) -> dict[str, Any]:
    from robowalk.io.loads import read_external_loads

    loads = read_external_loads(path)
    sides: dict[str, str] = {}
    for ext in loads:
        body = ext.spec.applied_to_body
        side = "left" if body.endswith("_l") else "right" if body.endswith("_r") else None
        if side is not None:
            sides[ext.spec.force_identifier] = side
    info = _grf_info(loads.storage, sides)
    info["kind"] = "external loads"
    info["datafile"] = loads.datafile
    for ext in loads:
        entry = info["forces"].setdefault(ext.spec.force_identifier, {})
        entry.update(
            {
                "name": ext.spec.name,
                "applied_to_body": ext.spec.applied_to_body,
                "expressed_in": ext.spec.force_expressed_in_body,
                "point": ext.spec.point_identifier,
                "torque": ext.spec.torque_identifier,
            }
        )
    return info


def _declared(path: Path) -> dict[str, list[str]]:
    """What an .osim file declares (bodies, joints, coordinates), read as plain XML."""
    import xml.etree.ElementTree as ET

    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError):
        return {}
    out: dict[str, list[str]] = {"bodies": [], "joints": [], "coordinates": []}
    for elem in root.iter():
        name = elem.get("name")
        if name is None:
            continue
        if elem.tag == "Body":
            out["bodies"].append(name)
        elif elem.tag.endswith("Joint") and elem.tag != "Joint":
            out["joints"].append(f"{name} ({elem.tag})")
        elif elem.tag == "Coordinate":
            out["coordinates"].append(name)
    return out


def _exact_info(path: Path) -> dict[str, Any]:
    """What the exact (3D) reader makes of a model: what ``robowalk id`` uses."""
    try:
        exact = robowalk.ExactModel.from_osim(path)
    except robowalk.RobowalkError as e:
        return {"accepted": False, "refused": str(e)}
    kinds = exact.coordinate_kinds
    return {
        "accepted": True,
        "mass_kg": exact.total_mass,
        "bodies": len(exact.body_names),
        "coordinates": [
            {"name": c, "kind": k} for c, k in zip(exact.coordinate_names, kinds, strict=True)
        ],
        "nodes": int(exact._core.node_count),
        "notes": list(exact.notes),
        "sagittal": _sagittal_info(exact),
        "device": _device_info(exact),
    }


def _device_info(exact: robowalk.ExactModel) -> dict[str, Any]:
    """Whether the device can act on the model read exactly (docs/model.md §16.10):
    the pelvis, knees and ankles found by OpenSim's naming, a floating or planar base."""
    try:
        sides = exact.sides
        for side in ("l", "r"):
            exact.joint_of(f"ankle_angle_{side}")
        exact._core.base_coordinates()  # the contact solve's own check of the base
    except robowalk.RobowalkError as e:
        return {"usable": False, "why": str(e) or "no joint to ground"}
    return {"usable": True, "knees": list(sides.knees), "contacts": list(sides.feet)}


def _sagittal_info(exact: robowalk.ExactModel) -> dict[str, Any]:
    """Whether the device can use the model's sagittal reduction, and its coordinates."""
    try:
        reduced = exact.sagittal()
        _ = reduced.sides  # the device needs the pelvis, knees and ankles
    except robowalk.RobowalkError as e:
        return {"usable": False, "why": str(e)}
    return {"usable": True, "coordinates": list(reduced.coordinate_names)}


def _model_info(path: Path) -> dict[str, Any]:
    from robowalk.errors import RobowalkError as _Error

    info: dict[str, Any] = {"kind": "model", "declared": _declared(path)}
    info["exact"] = _exact_info(path)
    try:
        model = robowalk.HumanModel.from_osim(path, joints="ideal")
    except _Error as e:
        info.update({"accepted": False, "refused": str(e)})
        return info
    spec = model.spec
    rotational = model.is_rotational()
    info.update(
        {
            "accepted": True,
            "name": model.name,
            "mass_kg": model.total_mass,
            "gravity_m_s2": [float(g) for g in model.gravity],
            "weight_N": model.weight,
            "bodies": [
                {"name": b.name, "mass_kg": b.mass, "com_m": list(b.com), "izz_kg_m2": b.izz}
                for b in spec.bodies
            ],
            "joints": [
                {"name": j.name, "kind": j.kind, "coordinates": list(j.coordinates)}
                for j in spec.joints
            ],
            "coordinates": [
                {"name": c, "unit": "rad" if r else "m"}
                for c, r in zip(model.coordinate_names, rotational, strict=True)
            ],
            "notes": list(model.notes),
        }
    )
    welded = sorted(set(info["declared"].get("bodies", [])) - {b.name for b in spec.bodies})
    info["welded_into_others"] = welded
    try:
        sides = model.sides
        info["device_attachment"] = {
            "pelvis": sides.pelvis,
            "feet": list(sides.feet),
            "knees": list(sides.knees),
        }
    except ConfigError as e:
        info["device_attachment"] = {"refused": str(e)}
    return info


def _motion_info(path: Path, storage: Any, args: argparse.Namespace) -> dict[str, Any]:
    time_ = np.asarray(storage.time, dtype=float)
    info: dict[str, Any] = {
        "kind": "motion",
        "name": storage.name,
        "in_degrees": storage.in_degrees,
        "columns": list(storage.labels[1:]),
        **_time_info(time_),
    }
    model = robowalk.HumanModel.from_osim(args.model)
    present = [c for c in model.coordinate_names if storage.has(c)]
    missing = [c for c in model.coordinate_names if not storage.has(c)]
    info["model"] = {
        "path": str(args.model),
        "name": model.name,
        "coordinates_present": present,
        "coordinates_missing": missing,
        "extra_columns": [c for c in storage.labels[1:] if c not in model.coordinate_names],
    }
    if not missing:
        grf = args.grf
        gait = robowalk.Gait.from_opensim(path, grf, model=model)
        source = (
            f"the GRF of {grf} (vertical force > {_CONTACT_THRESHOLD:g} N)"
            if grf is not None
            else "the kinematics, no --grf given (a foot touches while its lowest point is "
            "within 0.02 m of the lowest point of either foot)"
        )
        info["phases"] = _phase_info(gait.time, gait.phase, source)
        if grf is not None:
            info["grf_weight"] = _loads_info(grf)["weight"]
    return info


def _file_info(args: argparse.Namespace) -> dict[str, Any]:
    path = Path(args.file)
    if not path.is_file():
        what = "does not exist" if not path.exists() else "is not a file"
        raise ConfigError(f"{path}: {what}")
    suffix = path.suffix.lower()
    if suffix == ".osim":
        info = _model_info(path)
    elif suffix == ".xml":
        info = _loads_info(path)
    elif suffix in (".mot", ".sto"):
        storage = read_storage(path)
        if storage.labels[1:] and all(
            c.endswith(("_moment", "_force")) for c in storage.labels[1:]
        ):
            info = {
                "kind": "generalized forces (inverse dynamics output)",
                "columns": list(storage.labels[1:]),
                **_time_info(np.asarray(storage.time, dtype=float)),
            }
        elif _force_sets(storage.labels):
            info = _grf_info(storage)
            info["kind"] = "ground reaction force data"
            info["note"] = (
                "which force is which foot is written in the ExternalLoads .xml that points to "
                "this file; give that to 'robowalk info' for the phases"
            )
        else:
            info = _motion_info(path, storage, args)
    else:
        raise ConfigError(
            f"{path}: unknown kind of file {suffix or '(no suffix)'}; expected .osim, "
            ".mot, .sto or an ExternalLoads .xml"
        )
    return {"file": str(path), **info}


def _fmt(v: Any, spec: str = ".4g") -> str:
    return "n/a" if v is None else format(v, spec)


def _spans_text(spans: Sequence[Sequence[float]]) -> str:
    return ", ".join(f"{_t(a)}–{_t(b)} s" for a, b in spans) or "never"


def _weight_line(w: Mapping[str, Any]) -> str:
    if w["body_weight_N"] is None:
        return f"body weight: n/a ({w['note']})"
    cycles = f"{w['cycles']} whole gait cycle{'s' if w['cycles'] != 1 else ''}"
    return (
        f"body weight {w['body_weight_N']:.1f} N ({w['mass_kg']:.2f} kg at g = "
        f"{_STANDARD_GRAVITY} m/s²): the mean vertical force over {cycles} "
        f"({_spans_text([w['over_s']])})"
    )


def _info_lines(info: Mapping[str, Any]) -> list[str]:
    kind = info["kind"]
    lines = [f"{info['file']}: {kind}"]
    if kind == "model":
        decl = info.get("declared") or {}
        if decl:
            lines.append(
                f"  the file declares {len(decl['bodies'])} bodies, {len(decl['joints'])} "
                f"joints, {len(decl['coordinates'])} coordinates"
            )
        exact = info.get("exact") or {}
        if exact.get("accepted"):
            kinds = [c["kind"] for c in exact["coordinates"]]
            counts = ", ".join(f"{kinds.count(k)} {k}" for k in dict.fromkeys(kinds))
            lines.append(
                f"  with exact joints (robowalk id): {exact['bodies']} bodies, "
                f"{len(kinds)} coordinates ({counts}), {exact['mass_kg']:.3f} kg"
            )
            lines.extend(f"    note: {n}" for n in exact["notes"])
        elif exact:
            lines.append(f"  REFUSED with exact joints: {exact['refused']}")
        device = exact.get("device") or {}
        if device.get("usable"):
            lines.append(
                "  analyze/optimize/compare/animate --model: the device acts on this user "
                f"with exact joints (docs/model.md §16.10; knees {', '.join(device['knees'])}, "
                f"on the ground {', '.join(device['contacts'])})"
            )
        elif device:
            lines.append(f"  the device cannot act on it with exact joints: {device['why']}")
        if not info["accepted"]:
            lines.append(f"  REFUSED by robowalk's planar reader: {info['refused']}")
            sagittal = exact.get("sagittal") or {}
            if sagittal.get("usable"):
                lines.append(
                    "  its sagittal reduction (ExactModel.sagittal(), docs/model.md §16.8): "
                    + ", ".join(sagittal["coordinates"])
                )
            elif sagittal:
                lines.append(f"  its sagittal reduction cannot carry the device: {sagittal['why']}")
            return lines
        lines.append("  with --joints ideal (the paper's planar form, ideal knees):")
        lines.append(
            f"  {info['name']}: mass {info['mass_kg']:.3f} kg, weight {info['weight_N']:.1f} N "
            f"(gravity {info['gravity_m_s2'][0]:g}, {info['gravity_m_s2'][1]:g} m/s²)"
        )
        lines.append(f"  kept: {len(info['bodies'])} rigid bodies")
        for b in info["bodies"]:
            lines.append(f"    {b['name']:<12} {b['mass_kg']:8.3f} kg")
        if info["welded_into_others"]:
            lines.append("  welded into their parents: " + ", ".join(info["welded_into_others"]))
        lines.append("  joints: " + ", ".join(f"{j['name']} ({j['kind']})" for j in info["joints"]))
        lines.append(
            f"  {len(info['coordinates'])} coordinates: "
            + ", ".join(f"{c['name']} ({c['unit']})" for c in info["coordinates"])
        )
        dev = info["device_attachment"]
        if "refused" in dev:
            lines.append(f"  the device cannot attach: {dev['refused']}")
        else:
            lines.append(
                f"  device attaches to {dev['pelvis']} (seat), feet {', '.join(dev['feet'])}; "
                f"knees {', '.join(dev['knees'])}"
            )
        for note in info["notes"]:
            lines.append(f"  note: {note}")
        return lines
    lines.append(
        f"  {info['samples']} samples at {_fmt(info['rate_hz'], '.4g')} Hz, "
        f"{_t(info['start_s'])}–{_t(info['end_s'])} s"
    )
    if kind.startswith("generalized"):
        units = ", ".join(
            f"{c} ({'N' if c.endswith('_force') else 'N·m'})" for c in info["columns"]
        )
        lines.append(f"  {len(info['columns'])} columns: {units}")
    elif kind == "motion":
        unit = {True: "degrees", False: "radians", None: "units not stated"}[info["in_degrees"]]
        lines.append(f"  {len(info['columns'])} columns ({unit}): {', '.join(info['columns'])}")
        m = info["model"]
        if m["coordinates_missing"]:
            lines.append(
                f"  lacks coordinates of {m['name']}: {', '.join(m['coordinates_missing'])}"
            )
        else:
            lines.append(f"  holds every coordinate of {m['name']}")
        if "grf_weight" in info:
            lines.append("  GRF " + _weight_line(info["grf_weight"]))
    else:
        if "datafile" in info:
            lines.append(f"  data: {info['datafile']}")
        for prefix, f in info["forces"].items():
            who = f" → {f['applied_to_body']} ({f['side']})" if f.get("applied_to_body") else ""
            lines.append(
                f"  {prefix}*{who}: peak vertical {f['peak_vertical_N']:.1f} N; "
                f"loaded {_spans_text(f['contact'])}"
            )
        lines.append("  " + _weight_line(info["weight"]))
        if "note" in info:
            lines.append(f"  note: {info['note']}")
    ph = info.get("phases")
    if ph:
        counts = ", ".join(f"{p} {n}" for p, n in ph["samples"].items())
        lines.append(f"  phases from {ph['from']}: {counts} samples")
        for p, spans in ph["periods"].items():
            lines.append(f"    {p:<6} {_spans_text(spans)}")
    return lines


def _cmd_info(args: argparse.Namespace) -> int:
    import json

    from robowalk.results import jsonable

    info = _file_info(args)
    if args.json:
        print(json.dumps(jsonable(info), indent=2, ensure_ascii=False))
    else:
        print("\n".join(_info_lines(info)))
    return 2 if info.get("accepted") is False else 0


def _pareto_parser(sub: Any) -> None:
    p = sub.add_parser(
        "pareto",
        help="the non-dominated designs: knee torque, motor torque, Fx",
        formatter_class=_Formatter,
        description=_wrap(
            "Searches the designs no other design beats in every objective (NSGA-II or "
            "NSGA-III, pymoo), under the constraints of docs/model.md §9: the user's RMS knee "
            "torque (both knees, N·m), the RMS stance motor torque (N·m) and the RMS "
            "disturbing force Fx (N) over the window. The intuitive design and the three "
            "strategies' optima are placed on the figures."
        ),
        epilog="writes:\n"
        "  front.csv         the non-dominated designs (m, °), LL₁ and their objectives\n"
        "  pareto.json       summary: ranges, references, hypervolume, timings\n"
        "  hypervolume.csv   hypervolume of each generation's front\n"
        "  pareto.png        the front's 2-D projections; pareto_3d.png a 3-D view\n"
        "  weight_sweep.csv, weight_sweep.png   with --weight-sweep: the weighted sums'\n"
        "                    optima (J₃ and J₂ over a log grid of weights) on the front",
    )
    _common(p, "pareto")
    p.add_argument(
        "--objectives",
        metavar="NAMES",
        default="knee,motor,fx",
        help="two or three of knee, motor, fx (default: %(default)s)",
    )
    p.add_argument(
        "--algorithm", choices=("nsga2", "nsga3"), default="nsga2", help="(default: nsga2)"
    )
    p.add_argument(
        "--population", metavar="N", type=_positive_int, default=100, help="(default: 100)"
    )
    p.add_argument(
        "--generations", metavar="N", type=_positive_int, default=100, help="(default: 100)"
    )
    _seed_and_bounds(p)
    p.add_argument(
        "--no-references",
        action="store_true",
        help="do not run the intuitive design and the three strategies for the figures",
    )
    p.add_argument(
        "--weight-sweep",
        action="store_true",
        help="also optimize J₃ and J₂ over a log grid of weights (113 PSO runs) and place "
        "the optima on the front (docs/tradeoffs.md)",
    )
    p.add_argument(
        "--sweep-particles",
        metavar="N",
        type=_positive_int,
        default=500,
        help="--weight-sweep: particles of each PSO (default: %(default)s)",
    )
    p.add_argument(
        "--sweep-iterations",
        metavar="N",
        type=_positive_int,
        default=100,
        help="--weight-sweep: iterations of each PSO (default: %(default)s)",
    )
    _device_options(p)


def _cmd_pareto(args: argparse.Namespace) -> int:
    import robowalk.plots as plots
    from robowalk.pareto import pareto, sweep_figure, weight_sweep, weight_sweep_summary

    objectives = tuple(o.strip() for o in args.objectives.split(",") if o.strip())
    model, gait, grf = _load(args)
    aug = robowalk.AugmentedModel(model, gait, args.p, contact=args.contact)
    bounds = dict(args.bound) or None
    front = pareto(
        aug,
        objectives=objectives,
        algorithm=args.algorithm,
        population=args.population,
        generations=args.generations,
        seed=args.seed,
        window=args.window,
        bounds=bounds,
        references=not args.no_references,
    )
    sweep = None
    if args.weight_sweep:
        sweep = weight_sweep(
            aug,
            objectives=objectives,
            particles=args.sweep_particles,
            iterations=args.sweep_iterations,
            seed=args.seed,
            window=args.window,
            bounds=bounds,
        )
    extra: dict[str, Any] = {"inputs": _inputs(args, grf)}
    with _results_folder(args) as tmp:
        if sweep is not None:
            extra["weight_sweep"] = weight_sweep_summary(front, sweep)
            from robowalk.landscape import csv_text

            atomic_write_text(tmp / "weight_sweep.csv", csv_text(sweep.columns()))
            plots.save(sweep_figure(front, sweep), tmp / "weight_sweep.png")
        front.write_files(tmp, extra)
    s = front.summary()
    print(
        f"Pareto front ({front.algorithm}, {front.population} × {front.generations}, seed "
        f"{front.seed}): {s['front_size']} feasible non-dominated designs, "
        f"{front.evaluations} evaluations in {front.wall_time:.2f} s "
        f"({front.evaluation_time:.3f} s in the evaluator)"
    )
    units = {"knee": "knee torque (N·m)", "motor": "stance motor torque (N·m)", "fx": "Fx (N)"}
    for name, (lo, hi) in s["ranges"].items():
        print(f"  RMS {units[name]:<26} {lo:8.2f} – {hi:8.2f}")
    for name, ref in s["references"].items():
        values = ", ".join(f"{k} {v:.2f}" for k, v in ref["objectives"].items())
        print(f"  {name:<11} {values}; front within {100 * ref['front_coverage']:+.2f}%")
    if "weight_sweep" in extra:
        w = extra["weight_sweep"]
        print(
            f"  weight sweep: {w['feasible_runs']}/{w['runs']} feasible optima; largest convexity "
            f"gap of the front {w['convexity_gap_max']:.2g} of its range"
        )
    _wrote(args.out)
    return 0


def _tolerance_arg(text: str) -> dict[str, float]:
    """``dL,dr,dR,dθ`` (m, m, m, °), each positive."""
    values = _floats(text, "tolerance")
    if len(values) != 4 or min(values) <= 0:
        raise argparse.ArgumentTypeError(
            f"tolerance {text!r}: expected 4 positive numbers dL,dr,dR (m),dθopt (°)"
        )
    return dict(zip(("L", "r", "R", "theta_opt_deg"), values, strict=True))


def _p_range_arg(text: str) -> tuple[float, float]:
    values = _floats(text, "p range")
    if len(values) != 2 or not 0 <= values[0] < values[1] <= 1:
        raise argparse.ArgumentTypeError(f"p range {text!r}: expected LO,HI with 0 ≤ LO < HI ≤ 1")
    return values[0], values[1]


def _sensitivity_parser(sub: Any) -> None:
    p = sub.add_parser(
        "sensitivity",
        help="how robust one design is to tolerances and to p",
        formatter_class=_Formatter,
        description=_wrap(
            "Re-analyses one design with each variable moved by ± its manufacturing "
            "tolerance (central finite differences) and at the 16 corners of the tolerance "
            "box (the worst case), and over a sweep of the support fraction p: peak |Tm|, "
            "RMS stance Tm, RMS Fx, mean knee torques, the cost, and the constraint margins "
            "(LL₁ − 0.20 m, min |θ₂| − 15°, min stance |Tm| − 8 N·m, reach)."
        ),
        epilog="writes:\n"
        "  sensitivity.md, sensitivity.csv   the table: nominal, derivatives, effect of\n"
        "                    each tolerance, corners' range, p sweep's range\n"
        "  sensitivity.json  everything, with the corners and the p sweep\n"
        "  tornado.png       the effect of each tolerance on every metric and margin\n"
        "  support_fraction.png  every metric and margin against p",
    )
    _common(p, "sensitivity")
    group = _device_options(p)
    group.add_argument(
        "--design",
        metavar="L,r,R,THETA",
        type=parse_design,
        default=Design.intuitive(),
        help="the design (m, m, m, °) (default: the intuitive design 0.55,0.55,0.20,30)",
    )
    group.add_argument(
        "--strategy",
        choices=STRATEGY_NAMES,
        default="hmil",
        help="whose cost the 'cost' row is: hmil (J₃) or whole-gait/per-sample (J₂) "
        "(default: %(default)s)",
    )
    group.add_argument(
        "--tolerance",
        metavar="DL,DR,DRR,DTHETA",
        type=_tolerance_arg,
        default=None,
        help="± tolerance of L, r, R (m) and θopt (°) (default: 0.005,0.005,0.005,1)",
    )
    group.add_argument(
        "--p-range",
        metavar="LO,HI",
        type=_p_range_arg,
        default=(0.2, 0.5),
        help="support fractions swept (default: 0.2,0.5)",
    )
    group.add_argument(
        "--p-points",
        metavar="N",
        type=_int_at_least(2),
        default=13,
        help="points of the p sweep (default: %(default)s)",
    )


def _cmd_sensitivity(args: argparse.Namespace) -> int:
    from robowalk.sensitivity import sensitivity

    model, gait, grf = _load(args)
    aug = robowalk.AugmentedModel(model, gait, args.p, contact=args.contact)
    result = sensitivity(
        aug,
        design=args.design,
        tolerance=args.tolerance,
        p_range=args.p_range,
        p_points=args.p_points,
        window=args.window,
        strategy=args.strategy,
    )
    with _results_folder(args) as tmp:
        result.write_files(tmp, {"inputs": _inputs(args, grf)})
    print(f"design {args.design}, p = {args.p:g}, window {_window_text(args.window)}")
    print(result.to_markdown(), end="")
    _wrote(args.out)
    return 0


# -- main ---------------------------------------------------------------------------


def _sweep_parser(sub: Any) -> None:
    p = sub.add_parser(
        "sweep",
        help="many optimizations (subjects × p × strategy × seed × device) in one table",
        formatter_class=_Formatter,
        description=_wrap(
            "Runs every task of a TOML sweep file (docs/population.md §4): subjects scaled "
            "to ANSUR II percentiles (female_p05 ... male_p95, or 'reference'), seat shares "
            "p, strategies, seeds and device settings; one optimization per task. Locally by "
            "default, on a process pool (--workers), on a new Dask LocalCluster "
            "(--local-workers) or on a running Dask scheduler (--scheduler). Resumable: "
            "each finished task is written into the folder at once, and running the same "
            "sweep into the same folder again skips them; a failing task is recorded with "
            "its error and the others go on."
        ),
        epilog="writes:\n"
        "  sweep.json            the tasks and subjects\n"
        "  tasks/<key>.json      one record per finished task (as it finishes)\n"
        "  table.csv, table.parquet   one row per task: settings, subject height (m) and\n"
        "                        mass (kg), best design, cost, analysis summary, status",
    )
    p.add_argument(
        "--config", metavar="TOML", dest="sweep_file", required=True, help="the sweep file"
    )
    # not the shared --config/--write-config of the other commands (an options file)
    p.set_defaults(config=None, write_config=None)
    p.add_argument(
        "--out",
        metavar="DIR",
        type=_out_path,
        default=Path("results/sweep"),
        help="the sweep folder (default: %(default)s)",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        metavar="N",
        type=_int_at_least(1),
        default=None,
        help="run on a local process pool of N processes",
    )
    where.add_argument(
        "--local-workers",
        metavar="N",
        type=_int_at_least(1),
        default=None,
        help="run on a new dask.distributed LocalCluster of N worker processes",
    )
    where.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="run on the dask.distributed scheduler at ADDRESS (tcp://host:8786)",
    )
    p.add_argument(
        "--threads-per-worker",
        metavar="N",
        type=_int_at_least(1),
        default=1,
        help="RAYON_NUM_THREADS of each worker process (default: %(default)s)",
    )
    p.add_argument(
        "--retry-failed", action="store_true", help="run again the tasks recorded as failed"
    )


def _cmd_sweep(args: argparse.Namespace) -> int:
    from robowalk.sweep import read_config, sweep

    config = read_config(args.sweep_file)
    progress = not args.quiet
    with contextlib.ExitStack() as stack:
        executor = None
        if args.local_workers is not None or args.scheduler is not None:
            try:
                import distributed
            except ImportError:
                raise ConfigError(
                    "--local-workers/--scheduler need dask.distributed: "
                    "pip install 'robowalk[cluster]'"
                ) from None
            target: Any = args.scheduler
            if target is None:
                target = stack.enter_context(
                    distributed.LocalCluster(
                        n_workers=args.local_workers,
                        threads_per_worker=1,
                        processes=True,
                        dashboard_address=None,
                        env={"RAYON_NUM_THREADS": str(args.threads_per_worker)},
                    )
                )
            executor = stack.enter_context(distributed.Client(target))
        table = sweep(
            config.tasks,
            executor,
            model=config.model,
            gait=config.gait,
            out=args.out,
            workers=args.workers,
            threads_per_worker=args.threads_per_worker,
            progress=progress,
            retry_failed=args.retry_failed,
        )
    failed = table[table["status"] != "ok"]
    print(f"{len(table)} tasks, {len(failed)} failed; table in {args.out}/table.csv")
    for _, row in failed.head(5).iterrows():
        print(f"  failed {row['key']} ({row['subject']}, {row['strategy']}): {row['error']}")
    return 0 if failed.empty else 1


_COMMANDS = {
    "id": _cmd_id,
    "analyze": _cmd_analyze,
    "optimize": _cmd_optimize,
    "compare": _cmd_compare,
    "animate": _cmd_animate,
    "plot": _cmd_plot,
    "info": _cmd_info,
    "landscape": _cmd_landscape,
    "pareto": _cmd_pareto,
    "sensitivity": _cmd_sensitivity,
    "sweep": _cmd_sweep,
}


def _error(message: str) -> int:
    text = " ".join(str(message).split())
    print(f"{PROG}: error: {text}", file=sys.stderr)
    return 2


def _show_warning(message: Any, category: Any, *_: Any, **__: Any) -> None:
    print(f"{PROG}: warning: {message}", file=sys.stderr)


def _isatty(stream: Any) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def _use_agg() -> None:
    """Render off-screen, unless the caller's pyplot already runs (e.g. in a notebook)."""
    if "matplotlib.pyplot" not in sys.modules:
        import matplotlib

        matplotlib.use("Agg")


#: Options whose value may start with "-" (a negative number first in a list).
_VALUE_OPTIONS = ("--design", "--bound", "--weights", "--window")


def _join_values(argv: Sequence[str]) -> list[str]:
    """``--design -0.5,0.5,...`` as ``--design=-0.5,0.5,...``: argparse would otherwise take
    the value for an option and report "expected one argument"."""
    out: list[str] = []
    args = list(argv)
    i = 0
    while i < len(args):
        if args[i] in _VALUE_OPTIONS and i + 1 < len(args) and args[i + 1].startswith("-"):
            value = args[i + 1]
            if len(value) > 1 and (value[1].isdigit() or value[1] == "."):
                out.append(f"{args[i]}={value}")
                i += 2
                continue
        out.append(args[i])
        i += 1
    return out


class _Terminated(KeyboardInterrupt):
    """SIGTERM (``timeout``, batch schedulers), handled like Ctrl-C: every temporary is
    removed and nothing half-written is left."""


def _on_sigterm(signum: int, frame: Any) -> None:
    raise _Terminated()


@contextlib.contextmanager
def _sigterm_as_interrupt() -> Any:
    """Turns SIGTERM into :class:`_Terminated` while the command runs (main thread only)."""
    try:
        previous = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:  # not the main thread: leave signals to the caller
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _quiet_broken_pipe() -> int:
    """stdout was closed early (``robowalk analyze | head -1``): stop quietly, as Unix
    tools do, with the exit status of a process ended by SIGPIPE."""
    with contextlib.suppress(OSError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    return 128 + signal.SIGPIPE


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the ``robowalk`` command line; returns the exit code.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0 success, 2 bad input or usage, 130 interrupted (Ctrl-C), 143 terminated
        (SIGTERM), 141 standard output closed early.
    """
    parser = build_parser()
    process = argv is None  # this process is the command (not a call from a program)
    argv = _join_values(sys.argv[1:] if argv is None else argv)
    try:
        _startup.restore_ctrl_c(command=True)  # Ctrl-C is KeyboardInterrupt from here on
        with _sigterm_as_interrupt():
            code = _run(parser, argv)
        if process and code == 0:
            _exit_now(code)
        return code
    except _Terminated:
        print(f"\n{PROG}: terminated", file=sys.stderr)
        return _exit_now(128 + signal.SIGTERM) if process else 128 + signal.SIGTERM
    except KeyboardInterrupt:
        print(f"\n{PROG}: interrupted", file=sys.stderr)
        return _exit_now(130) if process else 130
    except BrokenPipeError:
        return _quiet_broken_pipe()


#: Commands whose process ends at once when they succeed or are interrupted (see
#: :func:`_exit_now`): they leave no thread, worker or handler that needs the
#: interpreter's shutdown (``sweep`` may leave a Dask cluster's, for one).
_QUICK_EXIT = frozenset({"id", "analyze", "optimize", "compare", "plot", "info"})

#: The command :func:`_run` is running or ran last (None before, or on a usage error).
_command: str | None = None


def _exit_now(code: int) -> int:
    """Ends the process now, without the interpreter's shutdown, if the command is one
    of :data:`_QUICK_EXIT` and no profiler or tracer (coverage) runs (else returns
    ``code``).

    By then every file is written and closed (or, interrupted, removed) and the figure
    workers have exited. The shutdown tears down numpy, scipy and the Rust core's thread
    pool (~0.1 s of a 1.5 s run), and after an early Ctrl-C it would run beside the
    thread still importing scipy (:func:`robowalk.smoothing.preload_scipy`), a daemon
    thread that the shutdown stops wherever it is, locks held."""
    if _command not in _QUICK_EXIT or sys.gettrace() is not None or sys.getprofile() is not None:
        return code  # (a profiler or coverage writes its data in the shutdown)
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(OSError, ValueError):  # (stdout is flushed already)
            stream.flush()
    os._exit(code)


def _run(parser: argparse.ArgumentParser, argv: Sequence[str]) -> int:
    global _command
    _command = None
    try:
        try:
            args = _parse(parser, argv)
        except _UsageError as e:
            return _error(str(e))
        except SystemExit as e:  # --help, --version
            return e.code if isinstance(e.code, int) else 0
        if args is None:  # --write-config
            return 0
        if args.command is None:
            parser.print_help(sys.stderr)
            return 2
        _command = args.command
        # progress bars only on a terminal (a redirected stderr would fill with them)
        args.quiet = bool(getattr(args, "quiet", False)) or not _isatty(sys.stderr)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            warnings.showwarning = _show_warning
            with args.warning_log.capture(), _figure_pool(args):
                code = _COMMANDS[args.command](args)
            sys.stdout.flush()
            return code
    except _UsageError as e:
        return _error(str(e))
    except RobowalkError as e:
        return _error(str(e))
    except BrokenPipeError:
        raise
    except OSError as e:
        where = f"{e.filename}: " if getattr(e, "filename", None) else ""
        return _error(f"{where}{e.strerror or e}")


# -- sharing: configuration files, figures in parallel, report.html ---------------------


def _share_options(parser: argparse.ArgumentParser, command: str) -> None:
    """``--config``, ``--write-config``, ``--no-figures`` (and ``--all-figures`` for
    compare) on one command's parser."""
    group = parser.add_argument_group("configuration and figures")
    group.add_argument(
        "--config",
        metavar="FILE",
        type=Path,
        default=None,
        help="read options from this TOML file (keys are the long option names, e.g. "
        f"particles = 200; a [{command}] table holds keys for this command only); options "
        "given on the command line override it; the merged options are saved as "
        "config.toml in the results folder",
    )
    group.add_argument(
        "--write-config",
        metavar="FILE",
        type=Path,
        default=None,
        help="write this command's options with their defaults, commented, as a TOML "
        "file to edit and use with --config, then exit (an existing file is kept unless "
        "--force)",
    )
    if command in ("id", "analyze", "optimize", "compare"):
        group.add_argument(
            "--no-figures",
            action="store_true",
            help="write no figures (tables, data and report.html only), for scripted runs",
        )
    if command == "compare":
        group.add_argument(
            "--all-figures",
            action="store_true",
            help="also draw each design's own figures in its folder (knee force, motor "
            "torque and Fx, knee torque, speed-torque); by default only the summary "
            "figures are drawn",
        )


def _command_parser(parser: argparse.ArgumentParser, command: str) -> argparse.ArgumentParser:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[command]
    raise KeyError(command)  # pragma: no cover


def _parse(parser: argparse.ArgumentParser, argv: Sequence[str]) -> argparse.Namespace | None:
    """Parses ``argv``; with ``--config`` the file's options become the defaults and the
    command line is parsed again over them. Handles ``--write-config`` (returns None)."""
    from robowalk import config

    args = parser.parse_args(argv)
    if args.command is None:
        return args
    sub = _command_parser(parser, args.command)
    if args.write_config is not None:
        path = config.write_default_config(args.write_config, args.command, sub, args.force)
        print(f"wrote {path}")
        return None
    if args.config is not None:
        sub.set_defaults(**config.load_config(args.config, args.command, sub))
        args = parser.parse_args(argv)
    args.config_values = dict(vars(args))
    args.config_values.setdefault("quiet", False)
    args.config_text = config.to_toml(args.config_values, args.command, sub)
    args.argv = list(argv)
    args.warning_log = _report().WarningLog()
    args.started = time.perf_counter()
    return args


def _report() -> Any:
    import robowalk.report as report

    return report


@contextlib.contextmanager
def _figure_pool(args: argparse.Namespace) -> Any:
    """Worker processes for the command's figures, started before the work begins (they
    import matplotlib meanwhile). ``id``'s one figure needs the model, which does not
    cross processes: it is drawn here."""
    no_figures = getattr(args, "no_figures", False)
    workers = 0 if no_figures or args.command == "id" else default_workers()
    if workers == 0 and not no_figures:
        _use_agg()  # drawn here; the workers choose Agg themselves (and import matplotlib)
    with FigurePool(workers) as pool:
        args.figure_pool = pool
        yield pool


class _Lazy:
    """A figure not drawn yet: the :mod:`robowalk.plots` function and its arguments."""

    def __init__(self, function: str, args: tuple[Any, ...], kwargs: dict[str, Any]) -> None:
        self.function, self.args, self.kwargs = function, args, kwargs


class _FigureWriter:
    """Stands in for :mod:`robowalk.plots` in the commands: ``plots.knee_force(a)``
    describes the figure, ``plots.save(fig, path)`` hands it to the figure pool (or
    drops it, with ``--no-figures``)."""

    def __init__(self, pool: FigurePool | None, draws: bool) -> None:
        self.pool = pool
        self.draws = draws

    def __getattr__(self, function: str) -> Any:
        if function.startswith("_"):
            raise AttributeError(function)

        def describe(*args: Any, **kwargs: Any) -> _Lazy:
            return _Lazy(function, args, kwargs)

        return describe

    def save(self, figure: _Lazy, path: Path) -> None:
        """Hands ``figure`` to the pool to be drawn into ``path`` (or drops it)."""
        if self.draws and self.pool is not None:
            self.pool.submit(FigureSpec(figure.function, Path(path), figure.args, figure.kwargs))


def _figure_writer(args: argparse.Namespace, draw: bool = True) -> _FigureWriter:
    pool = getattr(args, "figure_pool", None)
    if pool is None:  # a command called directly (tests): draw here
        _use_agg()
        pool = FigurePool(0)
        args.figure_pool = pool
    return _FigureWriter(pool, draws=draw and not getattr(args, "no_figures", False))


def _table6(comparison: robowalk.Comparison) -> Any:
    from robowalk.optimize import _cell

    columns = comparison.columns
    rows = [[_cell(row.get(k), fmt) for k, _, fmt in columns] for row in comparison.rows]
    return _report().Table(
        "Paper Table 6: the intuitive design and the three strategies",
        [c[1] for c in columns],
        rows,
    )


def _finish_folder(args: argparse.Namespace, tmp: Path, drawn: Sequence[Path] = ()) -> None:
    """``config.toml`` (the merged options) and ``report.html`` of a results folder, its
    figures in the order they were drawn (the summary figures first)."""
    from robowalk import config

    report = _report()
    text = getattr(args, "config_text", "")
    if text:
        atomic_write_text(tmp / config.CONFIG, text)
    found = sorted(tmp.glob("*.png")) + sorted(tmp.glob("*/*.png"))
    order = {Path(p).resolve(): k for k, p in enumerate(drawn)}
    figures = sorted(found, key=lambda f: order.get(f.resolve(), len(order)))
    notes = []
    if getattr(args, "no_figures", False):
        notes.append("Figures were not drawn (--no-figures).")
    elif args.command == "compare" and not getattr(args, "all_figures", False):
        notes.append(
            "Each design's own figures were not drawn; run with --all-figures to have them."
        )
    settings, tables = _saved_settings(tmp)
    timings = dict(getattr(args, "report_timings", {}))
    timings = {"total until this report": time.perf_counter() - args.started, **timings}
    report.write_report(
        tmp,
        report.Report(
            title=f"robowalk {args.command}: {args.out}",
            command=" ".join([PROG, *getattr(args, "argv", [args.command])]),
            tables=[*getattr(args, "report_tables", []), *tables],
            figures=[(f.relative_to(tmp).as_posix(), f) for f in figures],
            settings=settings,
            config=text,
            seed=getattr(args, "seed", None),
            timings=timings,
            warnings=list(args.warning_log.messages) if hasattr(args, "warning_log") else [],
            notes=notes,
        ),
    )


def _saved_settings(tmp: Path) -> tuple[dict[str, Any], list[Any]]:
    """The settings and headline numbers the command saved (summary.json, result.json)."""
    import json

    report = _report()
    settings: dict[str, Any] = {}
    tables = []
    for name, caption in (
        ("result.json", "Optimization result"),
        ("summary.json", "Summary of the design's analysis"),
    ):
        path = tmp / name
        if not path.is_file():
            continue
        data = json.loads(path.read_text(encoding="utf-8"))
        settings = data.pop("settings", settings) or settings
        rows = [(k, _short(v)) for k, v in data.items() if not isinstance(v, (dict, list))]
        rows += [(k, _short(v)) for k, v in data.items() if isinstance(v, dict)]
        tables.append(report.Table(caption, ("quantity", "value"), rows))
    comparison = tmp / "comparison.json"
    if comparison.is_file():
        settings = json.loads(comparison.read_text(encoding="utf-8")).get("settings", {})
    return settings, tables


def _short(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, dict):
        return ", ".join(f"{k} {_short(v)}" for k, v in value.items())
    return "–" if value is None else str(value)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
