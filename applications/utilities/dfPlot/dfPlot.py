#!/usr/bin/python3
# Debian's interpreter on purpose, not `#!/usr/bin/env python3`: python3-matplotlib and python3-numpy
# (etc/install-dependencies.sh) install into /usr/bin/python3, while a `python3` found first on PATH
# (pyenv, a venv, conda) usually has no matplotlib.
"""dfPlot: the figures of a dfdrl case, as PNG files (matplotlib, headless).

    dfPlot learning  [-case DIR] [-curve [LABEL=]PATH ...] [-average N] [-band minmax|std]
    dfPlot forces    [-case DIR] [-controlled FILE] [-uncontrolled FILE] [-from T] [-to T] [-lead T]
    dfPlot psd       [-case DIR] [-controlled FILE] [-uncontrolled FILE] [-StMax S]
    dfPlot sweep     [-case DIR] [-summary FILE]
    dfPlot policies  -results [LABEL=]PATH ... [-uncontrolledStdCl S]
    dfPlot vorticity [-case DIR] [-time T] [-mean] [-evaluation] [-range W] [-window X0,X1[,Y0,Y1]]
    dfPlot all       [-case DIR]          # every plot the case's files allow, into DIR/plots/

Common options: -case DIR (default: the current folder), -output FILE (default DIR/plots/<plot>.png),
-dpi N (default 150), -help (after a plot's name: its options). The inputs and the meaning of every
curve are documented in docs/post-processing.md ("Plots (dfPlot)").

Bad input (a missing file, a malformed row, a missing column) is one line naming the file (and its
line or column) on stderr and exit status 1; a bad option is exit status 2.
"""
import glob
import math
import os
import re
import sys

PROGRAM = "dfPlot"


class PlotError(Exception):
    """Bad or missing input: printed as one line, exit status 1."""


class NothingToPlot(PlotError):
    """The input exists but holds too little to draw (`all` skips such plots with a note)."""


class UsageError(Exception):
    """A bad command line: exit status 2."""


def note(message):
    print(f"{PROGRAM}: {message}", flush=True)


np = plt = LineCollection = PolyCollection = Normalize = None


def loadLibraries():
    """numpy, once the command line is understood (-help and usage errors stay quick), and whether
    matplotlib is there; None, or what is missing."""
    global np
    import importlib.util

    try:
        import numpy
    except ImportError as missing:
        return f"{missing} for {sys.executable}: install python3-numpy (etc/install-dependencies.sh)"
    if importlib.util.find_spec("matplotlib") is None:
        return f"no module named 'matplotlib' for {sys.executable}: install python3-matplotlib " \
               "(etc/install-dependencies.sh)"
    np = numpy
    return None


def loadMatplotlib():
    """matplotlib, when the first figure is made: bad input is reported without its import time."""
    global plt, LineCollection, PolyCollection, Normalize
    if plt is None:
        import matplotlib

        matplotlib.use("Agg")  # headless: no display on the cluster or in CI
        import matplotlib.pyplot
        import matplotlib.collections
        import matplotlib.colors

        plt = matplotlib.pyplot
        LineCollection, PolyCollection = matplotlib.collections.LineCollection, matplotlib.collections.PolyCollection
        Normalize = matplotlib.colors.Normalize


# --------------------------------------------------------------------------------------------------
# Tables: the project's .dat files (learningCurve.dat, coefficient.dat, psd.dat, summary.dat)
# --------------------------------------------------------------------------------------------------

class Table:
    """A commented, column-named text table. The last comment line before the first data row names
    the columns; `# key : value` comment lines are kept in `meta`. Columns are found by name, so
    added columns or another order still read."""

    def __init__(self, path, text=False):
        self.path = path
        self.meta = {}
        self.names = []
        self.headerLine = 0
        self.rows = []
        self.lineNumbers = []
        self.numeric = {}
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                content = f.read()
        except FileNotFoundError:
            raise PlotError(f"{path}: no such file")
        except OSError as e:
            raise PlotError(f"{path}: cannot read: {e.strerror}")
        lines = content.split("\n")
        complete = content.endswith("\n")
        if complete:
            lines.pop()
        for i, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            if line.lstrip().startswith("#"):
                body = line.lstrip()[1:]
                m = re.match(r"\s*([^:]+?)\s*:\s*(.*?)\s*$", body)
                if m:
                    self.meta[m.group(1)] = m.group(2)
                if not self.rows and body.strip():
                    sep = "\t" if "\t" in body else None
                    self.names = [n.strip() for n in body.strip().split(sep) if n.strip()]
                    self.headerLine = i
                continue
            if not self.names:
                raise PlotError(f"{path}:{i}: a data row before any header line naming the columns")
            fields = [s.strip() for s in line.split("\t")] if text else line.split()
            if len(fields) != len(self.names):
                if i == len(lines) and not complete:  # a writer killed in the middle of its last row
                    note(f"warning: {path}:{i}: dropped the unfinished last row")
                    continue
                raise PlotError(f"{path}:{i}: {len(fields)} values, but the header (line {self.headerLine}) "
                                f"names {len(self.names)} columns")
            self.rows.append(fields)
            self.lineNumbers.append(i)

    def __len__(self):
        return len(self.rows)

    def has(self, name):
        return name in self.names

    def require(self, *names):
        for name in names:
            if name not in self.names:
                where = f"{self.path}:{self.headerLine}" if self.headerLine else self.path
                raise PlotError(f"{where}: no column '{name}' (the header names: {' '.join(self.names) or 'nothing'})")

    def text(self, name):
        self.require(name)
        j = self.names.index(name)
        return [r[j] for r in self.rows]

    def column(self, name):
        """The column as floats; a value that is not a number is an error naming its line."""
        if name in self.numeric:
            return self.numeric[name]
        values = self.text(name)
        try:
            self.numeric[name] = np.array(values, dtype=float)
            return self.numeric[name]
        except ValueError:
            for value, line in zip(values, self.lineNumbers):
                try:
                    float(value)
                except ValueError:
                    raise PlotError(f"{self.path}:{line}: '{value}' in column '{name}' is not a number")
            raise

    def metaNumber(self, key, default):
        try:
            return float(self.meta[key])
        except (KeyError, ValueError):
            return default


def isNumber(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


class ForceHistory:
    """C_D, C_L, … of a forceCoeffs function object, restarts merged as lib/postProcessing/ForceHistory
    does: a later start time replaces the earlier rows from its first time on; the columns every file
    has are kept."""

    def __init__(self, files):
        tables = [Table(f) for f in files]
        for t in tables:
            t.require("Time", "Cd", "Cl")
        # a restart that stopped before its first step leaves a header without rows: it adds nothing
        if not any(len(t) for t in tables):
            raise NothingToPlot(f"{tables[0].path}: no rows")
        tables = [t for t in tables if len(t)]
        starts = []
        for t in tables:
            time = t.column("Time")
            bad = np.nonzero(np.diff(time) <= 0)[0]
            if bad.size:
                raise PlotError(f"{t.path}:{t.lineNumbers[bad[0] + 1]}: time {time[bad[0] + 1]:g} does not "
                                f"increase (the row before has {time[bad[0]]:g})")
            starts.append(time[0])
        order = np.argsort(starts, kind="stable")
        tables = [tables[i] for i in order]
        self.files = [t.path for t in tables]
        self.names = [n for n in tables[0].names if all(t.has(n) for t in tables)]
        self.meta = tables[0].meta
        self.columns = {n: np.empty(0) for n in self.names}
        for k, t in enumerate(tables):
            time = t.column("Time")
            end = tables[k + 1].column("Time")[0] if k + 1 < len(tables) else math.inf
            keep = time < end
            for n in self.names:
                self.columns[n] = np.concatenate([self.columns[n], t.column(n)[keep]])
        self.t = self.columns["Time"]

    def __getitem__(self, name):
        return self.columns[name]

    def controlNames(self, prefix):
        """The columns the controlled conditions report of one kind (prefix Qstar_, omega_), in file order."""
        return [n for n in self.names if n.startswith(prefix)]

    def window(self, t0, t1):
        """A copy holding the samples with t0 <= t <= t1."""
        part = object.__new__(ForceHistory)
        part.files, part.names, part.meta = self.files, self.names, self.meta
        keep = (self.t >= t0) & (self.t <= t1)
        part.columns = {n: v[keep] for n, v in self.columns.items()}
        part.t = part.columns["Time"]
        return part

    def describe(self, caseDir=None):
        """The files, relative to the case folder when inside it."""
        def short(f):
            r = os.path.relpath(f, caseDir) if caseDir else f
            return f if r.startswith("..") else r
        return " + ".join(short(f) for f in self.files)


def forceFiles(path, function="forceCoeffs"):
    """The coefficient.dat files of a file, a function-object folder or a case folder."""
    if os.path.isfile(path):
        return [path]
    folder = path
    if os.path.isdir(os.path.join(path, "postProcessing", function)):
        folder = os.path.join(path, "postProcessing", function)
    files = [f for f in glob.glob(os.path.join(folder, "*", "coefficient.dat"))
             if isNumber(os.path.basename(os.path.dirname(f)))]
    if not files:
        raise PlotError(f"{os.path.join(folder, '0', 'coefficient.dat')}: no such file "
                        f"(no force history under {folder})")
    return sorted(files, key=lambda f: float(os.path.basename(os.path.dirname(f))))


def liftPeriod(t, cl):
    """Mean period of C_L from its up-crossings of its mean (linear interpolation between samples),
    or None with fewer than two whole periods."""
    x = cl - cl.mean()
    up = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    if up.size < 3:
        return None
    tc = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    return (tc[-1] - tc[0]) / (tc.size - 1)


# --------------------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------------------

STYLE = {
    "font.size": 10, "axes.titlesize": 11, "axes.labelsize": 10, "legend.fontsize": 8.5,
    "figure.titlesize": 12, "axes.grid": True, "grid.alpha": 0.3, "savefig.facecolor": "white",
}
UNCONTROLLED = "0.35"
CONTROLLED = "tab:blue"
GROUP_COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown", "tab:cyan",
                 "tab:pink", "tab:olive", "tab:gray"]


def figureTitle(args, what, caseDir=None):
    """A figure's title: -title if given, else what it shows and the case it is of."""
    return args.get("title", f"{what} — {caseName(args.caseDir if caseDir is None else caseDir)}")


def caseName(caseDir):
    """The case as the figures' titles name it: the path as given, shortened from the left."""
    path = os.path.normpath(caseDir)
    if path == ".":
        path = os.path.basename(os.getcwd())
    parts = path.split(os.sep)
    if len(path) > 60 and len(parts) > 2:
        path = os.sep.join(["…"] + parts[-2:])
    return path


def figure(width, height, **kw):
    loadMatplotlib()
    plt.rcParams.update(STYLE)
    return plt.figure(figsize=(width, height), layout="constrained", **kw)


def roomForLegend(ax, fraction):
    """Raises the top of the y axis by `fraction` of the axes' height: a legend there covers no data."""
    lo, hi = ax.get_ylim()
    if ax.get_yscale() == "log":
        ax.set_ylim(lo, hi * (hi / lo) ** (fraction / (1 - fraction)))
    else:
        ax.set_ylim(lo, hi + (hi - lo) * fraction / (1 - fraction))


def save(fig, output, dpi):
    folder = os.path.dirname(output)
    if folder:
        os.makedirs(folder, exist_ok=True)
    try:
        fig.savefig(output, dpi=dpi)
    except (OSError, ValueError) as e:
        raise PlotError(f"{output}: cannot write: {e}")
    finally:
        plt.close(fig)
    note(f"wrote {output}")


# --------------------------------------------------------------------------------------------------
# learning: learning curves of one or several trainings
# --------------------------------------------------------------------------------------------------

SEED_SUFFIX = re.compile(r"-seed\d+$")


def learningCurveSources(spec):
    """(label, file, training case or None) of one -curve value: [LABEL=]PATH, PATH a learningCurve.dat,
    a training case, a probeSweep case or its sweep/ folder (every entry; label: the entry's name
    without -seed<k>)."""
    label = None
    if "=" in spec and not os.path.exists(spec):
        label, spec = spec.split("=", 1)
    path = spec
    if os.path.isfile(path):
        folder = os.path.dirname(os.path.abspath(path))
        inTraining = os.path.basename(folder) == "training"
        owner = os.path.dirname(folder) if inTraining else folder
        return [(label or SEED_SUFFIX.sub("", os.path.basename(owner)), path, owner if inTraining else None)]
    single = os.path.join(path, "training", "learningCurve.dat")
    if os.path.isfile(single):
        return [(label or SEED_SUFFIX.sub("", os.path.basename(os.path.abspath(path))), single, path)]
    sweep = path if os.path.basename(os.path.normpath(path)) == "sweep" else os.path.join(path, "sweep")
    sources = []
    for entry in sorted(glob.glob(os.path.join(sweep, "*", ""))):
        entry = os.path.normpath(entry)
        name = label or SEED_SUFFIX.sub("", os.path.basename(entry))
        training = os.path.join(entry, "training", "learningCurve.dat")
        results = os.path.join(entry, "results", "learningCurve.dat")  # an entry collected from elsewhere
        if os.path.isfile(training):
            sources.append((name, training, entry))
        elif os.path.isfile(results):
            sources.append((name, results, None))
    if sources:
        return sources
    if not os.path.exists(path):
        raise PlotError(f"{path}: no such file or folder")
    raise PlotError(f"{single}: no such file (and no sweep/*/training/ or sweep/*/results/learningCurve.dat "
                    f"in {path})")


def movingAverage(x, n):
    """Trailing mean over the last n values (fewer at the start)."""
    if n <= 1:
        return x
    c = np.cumsum(np.insert(x, 0, 0.0))
    i = np.arange(1, x.size + 1)
    lo = np.maximum(i - n, 0)
    return (c[i] - c[lo]) / (i - lo)


def readLearningCurve(path):
    t = Table(path)
    t.require("episode", "return", "Cd", "stdCl")
    if not len(t):
        raise NothingToPlot(f"{path}: no episodes yet")
    order = np.argsort(t.column("episode"), kind="stable")
    run = {n: t.column(n)[order] for n in ("episode", "return", "Cd", "stdCl")}
    if t.meta.get("episodes") != "counted from 1":  # dfTrain before it counted from 1, as its log does
        run["episode"] = run["episode"] + 1
    if t.has("dragReduction"):
        dr = t.column("dragReduction")[order]
        run["baselineCd"] = np.median(run["Cd"] / (1.0 - dr / 100.0))  # Cd / (1 - DR) is C_D,baseline
    return run


def readEvaluation(curvePath):
    """dfTrain's evaluation.dat beside a learningCurve.dat (deterministic episodes every
    evaluationInterval), or None if there is none."""
    path = os.path.join(os.path.dirname(curvePath), "evaluation.dat")
    if not os.path.isfile(path):
        return None
    t = Table(path)
    t.require("episodes", "return", "Cd", "stdCl")
    if not len(t):
        return None
    order = np.argsort(t.column("episodes"), kind="stable")
    return {n: t.column(n)[order] for n in ("episodes", "return", "Cd", "stdCl")}


# The panels of the diagnostics figure, per algorithm (dfTrain's diagnostics.dat names it in its first
# line, "…: SAC diagnostics"; docs/rl.md): (title, y label, columns, log scale).
DIAGNOSTIC_PANELS = {
    "SAC": [
        ("critic losses", r"$J_Q$", ["criticLoss1", "criticLoss2"], True),
        ("actor loss", r"$J_\pi$", ["actorLoss"], False),
        ("mean Q", r"mean $\min_i Q_i(s, \tilde a)$", ["meanQ"], False),
        ("temperature", r"$\alpha$", ["alpha"], True),
        ("entropy", r"$-$mean log $\pi$", ["entropy"], False),
        ("gradient norms", r"$\|\nabla\|_2$", ["criticGradNorm1", "criticGradNorm2", "actorGradNorm"], True),
    ],
    "PPO": [
        ("policy loss", r"$-L^{CLIP}$", ["policyLoss"], False),
        ("value loss", r"$(V - \hat R)^2$", ["valueLoss"], True),
        ("entropy", r"$-$mean log $\pi$", ["entropy"], False),
        ("approximate KL", r"KL$(\pi_{old} \| \pi)$", ["approxKl"], True),
        ("clip fraction", "share of samples clipped", ["clipFraction"], False),
        ("gradient norms", r"$\|\nabla\|_2$", ["actorGradNorm", "valueGradNorm"], True),
    ],
}


def diagnosticsAlgorithm(path):
    """The algorithm a diagnostics.dat belongs to, from its first line (SAC for files that do not say)."""
    with open(path) as f:
        first = f.readline()
    m = re.search(r"\): (\w+) diagnostics", first)
    return m.group(1) if m and m.group(1) in DIAGNOSTIC_PANELS else "SAC"


def readDiagnostics(curvePath):
    """dfTrain's diagnostics.dat beside a learningCurve.dat, or None if there is none (or no rows); its
    columns by name, and "algorithm"."""
    path = os.path.join(os.path.dirname(curvePath), "diagnostics.dat")
    if not os.path.isfile(path):
        return None
    algorithm = diagnosticsAlgorithm(path)
    t = Table(path)
    names = ["episode"] + [c for _, _, columns, _ in DIAGNOSTIC_PANELS[algorithm] for c in columns]
    t.require(*names)
    if not len(t):
        return None
    order = np.argsort(t.column("episode"), kind="stable")
    d = {n: t.column(n)[order] for n in names}
    d["algorithm"] = algorithm
    return d


def drawGroup(ax, x, curves, colour, style, label, band, faint=None, marker=None):
    """One group of runs on `ax`: a single run (with its raw values `faint` behind) or the runs' mean
    with a band (min–max or ±1 std)."""
    mean = curves.mean(axis=0)
    if len(curves) == 1:
        if faint is not None:
            ax.plot(x, faint, color=colour, lw=0.6, alpha=0.35)
        ax.plot(x, mean, color=colour, lw=1.6, ls=style, marker=marker, ms=4, label=label)
        return
    if band == "minmax":
        lo, hi = curves.min(axis=0), curves.max(axis=0)
    else:
        s = curves.std(axis=0)
        lo, hi = mean - s, mean + s
    ax.fill_between(x, lo, hi, color=colour, alpha=0.2, lw=0)
    ax.plot(x, mean, color=colour, lw=1.6, ls=style, marker=marker, ms=4, label=f"{label} ({len(curves)} runs)")


def commonLength(label, runs, key, what):
    """The runs' common number of rows of `key`, with a note when they differ."""
    length = min(r[key].size for r in runs)
    if any(r[key].size != length for r in runs):
        note(f"learning: group '{label}': {what} of different lengths, drawn to their common {length} rows")
    return length


def plotDiagnostics(groups, algorithm, n, band, output, dpi, title):
    """The diagnostics of every group that has them (all of one algorithm), one panel per quantity
    (DIAGNOSTIC_PANELS)."""
    panels = DIAGNOSTIC_PANELS[algorithm]
    fig = figure(12, 9)
    axes = fig.subplots(3, 2, sharex=True).ravel()
    for k, (label, runs) in enumerate(groups.items()):
        colour = GROUP_COLOURS[k % len(GROUP_COLOURS)]
        length = commonLength(label, runs, "episode", "diagnostics")
        episode = runs[0]["episode"][:length]
        for (_, _, columns, _), ax in zip(panels, axes):
            for c, column in enumerate(columns):
                curves = np.array([movingAverage(r[column][:length], n) for r in runs])
                name = label if len(columns) == 1 else f"{label}: {column}"
                drawGroup(ax, episode, curves, colour, ["-", "--", ":"][c], name, band,
                          faint=runs[0][column][:length] if len(runs) == 1 else None)
    for (panel, ylabel, columns, log), ax in zip(panels, axes):
        ax.set_title(panel, fontsize=9, loc="left")
        ax.set_ylabel(ylabel)
        if log:
            ax.set_yscale("log")
        if len(columns) > 1 or len(groups) > 1:
            ax.legend(loc="best", fontsize=7)
    for ax in axes[-2:]:
        ax.set_xlabel("episode")
    fig.suptitle(title + f"\nmeans over each episode's {algorithm} updates" +
                 (f", moving average over the last {n} episodes" if n > 1 else ""), fontsize=10)
    save(fig, output, dpi)


def uncontrolledStdCl(trainingCase):
    """std C_L of the stored uncontrolled run over whole lift periods of its second half, or None."""
    try:
        history = ForceHistory(forceFiles(trainingCase))
    except PlotError:
        return None
    half = history.window(0.5 * (history.t[0] + history.t[-1]), history.t[-1])
    period = liftPeriod(half.t, half["Cl"]) if half.t.size > 2 else None
    if not period:
        return None
    periods = math.floor((half.t[-1] - half.t[0]) / period)
    return float(np.std(history.window(history.t[-1] - periods * period, history.t[-1])["Cl"]))


def plotLearning(args):
    specs = args.list("curve") or [args.caseDir]
    sources = []
    for spec in specs:
        sources += learningCurveSources(spec)
    groups = {}
    for label, path, _ in sources:
        groups.setdefault(label, []).append((path, readLearningCurve(path)))
    n = args.integer("average", 10, minimum=1)
    band = args.choice("band", "minmax", ["minmax", "std"])

    fig = figure(8, 9)
    axes = fig.subplots(3, 1, sharex=True)
    panels = [("return", "return [-]"), ("Cd", r"mean $C_D$ over the episode [-]"),
              ("stdCl", r"std $C_L$ over the episode [-]")]
    baselines = set()
    evaluated = False
    for k, (label, runs) in enumerate(groups.items()):
        colour = GROUP_COLOURS[k % len(GROUP_COLOURS)]
        style = ["-", "--", ":"][k // len(GROUP_COLOURS) % 3]  # beyond ten groups
        length = commonLength(label, [r for _, r in runs], "episode", "runs")
        episode = runs[0][1]["episode"][:length]
        for (key, _), ax in zip(panels, axes):
            curves = np.array([movingAverage(r[key][:length], n) for _, r in runs])
            drawGroup(ax, episode, curves, colour, style, label, band,
                      faint=runs[0][1][key][:length] if len(runs) == 1 else None)
        # The deterministic evaluations (dfTrain's evaluation.dat), not smoothed: the policy's mean action.
        evaluations = [e for e in (readEvaluation(path) for path, _ in runs) if e is not None]
        if evaluations:
            evaluated = True
            count = commonLength(label, evaluations, "episodes", "evaluations")
            for (key, _), ax in zip(panels, axes):
                drawGroup(ax, evaluations[0]["episodes"][:count], np.array([e[key][:count] for e in evaluations]),
                          colour, ":", f"{label}: deterministic evaluation", band, marker="o")
        for _, r in runs:
            if "baselineCd" in r:
                baselines.add(round(float(r["baselineCd"]), 4))
    for value in sorted(baselines):
        axes[1].axhline(value, color=UNCONTROLLED, ls="--", lw=1.0, label=f"uncontrolled $C_D$ = {value:.4g}")
    stds = {round(v, 4) for v in (uncontrolledStdCl(c) for c in {c for _, _, c in sources if c}) if v}
    for value in sorted(stds):
        axes[2].axhline(value, color=UNCONTROLLED, ls="--", lw=1.0,
                        label=f"uncontrolled std $C_L$ = {value:.4g} (stored run, whole lift periods)")
    if len(baselines) == 1:  # one C_D,baseline: the drag reduction is a second scale of the same axis
        cd0 = next(iter(baselines))
        sec = axes[1].secondary_yaxis("right", functions=(lambda cd: 100 * (1 - cd / cd0),
                                                          lambda dr: cd0 * (1 - dr / 100)))
        sec.set_ylabel("drag reduction [%]")
    for (_, ylabel), ax in zip(panels, axes):
        ax.set_ylabel(ylabel)
    axes[-1].set_xlabel("episode")
    counts = {len(runs) for runs in groups.values()}
    what = [f"moving average over the last {n} episodes" if n > 1 else "every episode"]
    if n > 1 and 1 in counts:
        what.append("faint: every episode")
    if counts - {1}:
        what.append("several runs: their mean, the band " + ("min–max" if band == "minmax" else "±1 std")
                    + " of the runs' averages")
    if evaluated:
        what.append("dotted with markers: deterministic evaluations (tanh of the mean action, no exploration)")
    axes[0].set_title("\n".join(what), fontsize=8.5, loc="left")
    if len(groups) <= 4:
        axes[0].legend(loc="best")
    else:  # many groups: beside the panels, not over the curves
        axes[0].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
    for ax in axes[1:]:
        if any(line.get_linestyle() == "--" for line in ax.get_lines()):
            ax.legend(handles=[line for line in ax.get_lines() if line.get_linestyle() == "--"], loc="best")
    fig.suptitle(figureTitle(args, "Learning curves"))
    output = args.output("learning")
    save(fig, output, args.dpi)
    # The agents' diagnostics (dfTrain's diagnostics.dat) beside it: <output>Diagnostics.<ext>, and
    # <output>Diagnostics<algorithm>.<ext> for each algorithm when the curves come from several.
    diagnostics = {}
    for label, path, _ in sources:
        d = readDiagnostics(path)
        if d is not None:
            diagnostics.setdefault(d["algorithm"], {}).setdefault(label, []).append(d)
    stem, ext = os.path.splitext(output)
    for algorithm, groups in diagnostics.items():
        suffix = algorithm if len(diagnostics) > 1 else ""
        plotDiagnostics(groups, algorithm, n, band, stem + "Diagnostics" + suffix + ext, args.dpi,
                        f"{args.get('title', '')}: {algorithm} diagnostics" if args.has("title")
                        else f"{algorithm} diagnostics — {caseName(args.caseDir)}")


# --------------------------------------------------------------------------------------------------
# forces: C_D, C_L and Q* with and without control
# --------------------------------------------------------------------------------------------------

def liftAmplitudes(t, cl):
    """Peak-to-peak C_L of each whole period between up-crossings of its mean."""
    x = cl - cl.mean()
    up = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    return np.array([np.ptp(cl[a:b + 1]) for a, b in zip(up[:-1], up[1:])])


# The control columns of coefficient.dat (ControlledCondition::report): prefix → symbol, unit.
CONTROL_COLUMNS = {"Qstar_": ("$Q^*$", r"$= Q/(\bar U D)$ [-]"), "omega_": (r"$\omega$", "[rad/s]")}
SETTLED_SPREAD = 1.05  # the largest lift amplitude over the smallest, of a settled (periodic) stretch


def uncontrolledOverWindow(history, t0, t1):
    """The uncontrolled history over [t0, t1] and what was done to it: as it is when it covers the
    window; else shifted on by whole lift periods, if the stretch it is taken from is periodic
    (its lift amplitudes within 5 %). A stretch still in the start-up (a growing amplitude) is not
    the uncontrolled flow: then nothing is drawn there, and the text says why."""
    if history.t[0] <= t0 and history.t[-1] >= t1:
        return history.window(t0, t1), 0.0, "the stored run"
    missing = t1 - history.t[-1]
    tail = history.window(history.t[-1] - max(2.0 * (t1 - t0), 1.0), history.t[-1])
    period = liftPeriod(tail.t, tail["Cl"])
    nothing = history.window(1, 0)
    if not period:
        return nothing, 0.0, (f"no uncontrolled curve over the window: the stored run ends at {history.t[-1]:.4g} s "
                              "and its end holds no two lift periods to continue")
    k = math.ceil(missing / period - 1e-9)
    shift = k * period
    part = history.window(t0 - shift, t1 - shift)
    # judged with a period before it too, so that a short window still spans two periods
    judged = history.window(t0 - shift - period, t1 - shift)
    amplitudes = liftAmplitudes(judged.t, judged["Cl"])
    if amplitudes.size < 2 or amplitudes.max() > SETTLED_SPREAD * amplitudes.min():
        why = (f"its C_L amplitude goes from {amplitudes.min():.3g} to {amplitudes.max():.3g}: start-up, not the "
               "uncontrolled flow" if amplitudes.size >= 2 else "it holds fewer than two lift periods to tell")
        return nothing, 0.0, (f"no uncontrolled curve over the window: the stored run ends at {history.t[-1]:.4g} s, "
                              f"and [{judged.t[0]:.4g}, {judged.t[-1]:.4g}] s, which would continue it,\n"
                              f"is not periodic ({why})")
    part.t = part.t + shift
    return part, shift, f"the stored run shifted by {k} lift periods ({k} × {period:.4g} s)"


def robustLimits(values, spike=99.5):
    """Axis limits holding the values between their 0.5th and 99.5th percentiles, widened by 10 %;
    and whether some (a start-up spike) fall outside. With no outliers, the full range."""
    lo, hi = float(np.min(values)), float(np.max(values))
    plo, phi = np.percentile(values, [100.0 - spike, spike])
    span = max(phi - plo, 1e-12)
    # only clip what sticks out far: a sinusoid's own extremes are kept
    if hi - lo <= 1.5 * span:
        return lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), False
    return plo - 0.1 * span, phi + 0.1 * span, True


def plotForces(args):
    caseDir = args.caseDir
    controlled = None
    evaluation = os.path.join(caseDir, "evaluation")
    if args.has("controlled") or os.path.isdir(os.path.join(evaluation, "postProcessing", "forceCoeffs")):
        controlled = ForceHistory(forceFiles(args.get("controlled", evaluation)))
    uncontrolled = None
    if (args.has("uncontrolled") or controlled is None
            or os.path.isdir(os.path.join(caseDir, "postProcessing", "forceCoeffs"))):
        uncontrolled = ForceHistory(forceFiles(args.get("uncontrolled", caseDir)))
    # the whole controlled run; an uncontrolled run alone: its second half, past the start-up
    # transient (C_D ≈ 27 at t = 0 would flatten everything else)
    main = controlled or uncontrolled
    t0 = args.number("from", main.t[0] if controlled else 0.5 * (main.t[0] + main.t[-1]))
    t1 = args.number("to", main.t[-1])
    if not t1 > t0:
        raise UsageError(f"option -from/-to: an empty window [{t0:g}, {t1:g}]")

    fig = figure(10, 8.5)
    # one panel per kind of control column there is: the jets' Q*, the rotating walls' ω
    kinds = [k for k in CONTROL_COLUMNS if (controlled or uncontrolled).controlNames(k)]
    axes = fig.subplots(2 + len(kinds), 1, sharex=True, squeeze=False,
                        gridspec_kw={"height_ratios": [3, 3] + [1.8] * len(kinds)})[:, 0]
    caption = []
    # the stored run before the control starts, when the window starts with the control
    controlOn = controlled.t[0] if controlled is not None and uncontrolled is not None else None
    lead = args.number("lead", 0.2 * (t1 - t0)) if controlOn is not None and t0 <= controlOn else 0.0
    if controlled is not None:
        c = controlled.window(t0, t1)
        if c.t.size < 2:
            raise NothingToPlot(f"{controlled.describe()}: fewer than two samples in [{t0:g}, {t1:g}]")
        if uncontrolled is not None:
            before = uncontrolled.window(t0 - lead, t0) if lead > 0 else uncontrolled.window(1, 0)
            after, shift, how = uncontrolledOverWindow(uncontrolled, t0, t1)
            for name, ax in zip(("Cd", "Cl"), axes):
                if before.t.size:
                    ax.plot(before.t, before[name], color=UNCONTROLLED, lw=1.0, label="uncontrolled (stored run)")
                if after.t.size:
                    ax.plot(after.t, after[name], color=UNCONTROLLED, lw=1.0, ls="--",
                            label="uncontrolled, continued" if shift else "uncontrolled")
            if shift or not after.t.size:
                caption.append(f"dashed: uncontrolled over the controlled window = {how}" if after.t.size else how)
        for name, ax in zip(("Cd", "Cl"), axes):
            ax.plot(c.t, c[name], color=CONTROLLED, lw=1.0, label="controlled (evaluation)")
            if lead > 0:
                ax.axvline(controlOn, color="k", lw=0.8, ls=":")
        q = c
        title = figureTitle(args, "Forces with and without control", caseDir)
    else:
        u = uncontrolled.window(t0, t1)
        if u.t.size < 2:
            raise NothingToPlot(f"{uncontrolled.describe()}: fewer than two samples in [{t0:g}, {t1:g}]")
        for name, ax in zip(("Cd", "Cl"), axes):
            ax.plot(u.t, u[name], color=UNCONTROLLED, lw=1.0, label="uncontrolled")
        q = u
        title = figureTitle(args, "Forces", caseDir)
    axes[0].set_ylabel(r"$C_D$ [-]")
    axes[1].set_ylabel(r"$C_L$ [-]")
    # The first step after a restart or a switch-on kicks C_L far beyond the shedding: clip it.
    drawn = np.concatenate([line.get_ydata() for line in axes[1].get_lines()])
    low, high, clipped = robustLimits(drawn)
    if clipped:
        axes[1].set_ylim(low, high)
        caption.append(f"C_L axis clipped to the 0.5–99.5th percentiles: a spike (C_L from {drawn.min():.3g} "
                       f"to {drawn.max():.3g}) goes off the axis")
    for ax, kind in zip(axes[2:], kinds):
        symbol, unit = CONTROL_COLUMNS[kind]
        for k, name in enumerate(q.controlNames(kind)):
            ax.plot(q.t, q[name], lw=1.0, color=GROUP_COLOURS[(k + 2) % len(GROUP_COLOURS)],
                    label=f"{symbol} {name[len(kind):]}")
        ax.set_ylabel(f"{symbol} {unit}")
        ax.axhline(0.0, color="k", lw=0.5)
    if lead > 0:
        axes[0].annotate("control on", (controlOn, 1.0), xycoords=("data", "axes fraction"),
                         xytext=(3, -3), textcoords="offset points", va="top", fontsize=8.5)
    axes[0].set_xlim(t0 - lead, t1)
    axes[-1].set_xlabel(r"$t$ [s]")
    roomForLegend(axes[0], 0.15)
    axes[0].legend(loc="upper right", ncol=3)  # the line styles of both panels
    for ax, kind in zip(axes[2:], kinds):
        roomForLegend(ax, 0.3)
        ax.legend(loc="upper right", ncol=len(q.controlNames(kind)))
    fig.suptitle(title)
    sources = [f"controlled: {controlled.describe(caseDir)}"] if controlled is not None else []
    sources += [f"uncontrolled: {uncontrolled.describe(caseDir)}"] if uncontrolled is not None else []
    axes[0].set_title("\n".join(caption + sources), fontsize=7.5, loc="left")
    save(fig, args.output("forces"), args.dpi)


# --------------------------------------------------------------------------------------------------
# psd: spectra of C_D and C_L with and without control
# --------------------------------------------------------------------------------------------------

class Spectrum:
    def __init__(self, St, cd, cl, lRef, UInf, label):
        self.St, self.cd, self.cl, self.lRef, self.UInf, self.label = St, cd, cl, lRef, UInf, label


def readSpectrum(path, label):
    t = Table(path)
    t.require("St", "PSD_Cd", "PSD_Cl")
    if len(t) < 3:
        raise NothingToPlot(f"{path}: fewer than three frequencies")
    s = Spectrum(t.column("St"), t.column("PSD_Cd"), t.column("PSD_Cl"), t.metaNumber("lRef", 0.1),
                 t.metaNumber("magUInf", 1.0), label)
    s.meta = t.meta
    return s


def welch(x, dt, segment, overlap):
    """One-sided Welch density as lib/postProcessing/Spectrum.hpp (docs/post-processing.md): segments
    of `segment` samples every segment - round(overlap segment), mean removed, periodic Hann window,
    P_k = c_k / (f_s sum w^2) mean |X_k|^2 with c = 2 but for k = 0 and the Nyquist bin."""
    step = segment - int(round(overlap * segment))
    count = 1 + (x.size - segment) // step
    w = 0.5 * (1.0 - np.cos(2.0 * np.pi * np.arange(segment) / segment))
    power = np.zeros(segment // 2 + 1)
    for k in range(count):
        s = x[k * step:k * step + segment]
        power += np.abs(np.fft.rfft((s - s.mean()) * w)) ** 2
    c = np.full(power.size, 2.0)
    c[0] = 1.0
    if segment % 2 == 0:
        c[-1] = 1.0
    return np.fft.rfftfreq(segment, dt), c * power / (count * (1.0 / dt) * np.sum(w * w))


def welchOfHistory(history, duration, segmentTime, overlap, label):
    """The spectrum of the last `duration` of a force history, with dfEval's segment and overlap."""
    # Half a sample's slack, so that the window's first sample is kept when t_end - duration rounds above it.
    slack = 0.5 * (history.t[-1] - history.t[-2]) if history.t.size > 1 else 0.0
    t0 = history.t[-1] - duration
    part = history.window(t0 - slack, history.t[-1])
    dt = np.mean(np.diff(part.t)) if part.t.size > 1 else 0.0
    segment = int(round(segmentTime / dt)) if dt > 0 else 0
    if segment < 8 or segment > part.t.size:
        raise NothingToPlot(f"{history.describe()}: {part.t.size} samples over [{t0:g}, {history.t[-1]:g}] "
                            f"do not hold a Welch segment of {segmentTime:g} s")
    grid = part.t[0] + dt * np.arange(part.t.size)  # a varying step is interpolated, as forceSpectrum does
    f, cd = welch(np.interp(grid, part.t, part["Cd"]), dt, segment, overlap)
    _, cl = welch(np.interp(grid, part.t, part["Cl"]), dt, segment, overlap)
    lRef = float(history.meta.get("lRef", 0.1)) if isNumber(history.meta.get("lRef", "x")) else 0.1
    UInf = float(history.meta.get("magUInf", 1.0)) if isNumber(history.meta.get("magUInf", "x")) else 1.0
    return Spectrum(f * lRef / UInf, cd, cl, lRef, UInf,
                    f"{label} (Welch here over [{part.t[0]:.4g}, {part.t[-1]:.4g}] s, segment {segmentTime:.4g} s)")


def segmentOf(spectrum):
    """(window duration, segment time, overlap) from a psd.dat header."""
    window = re.search(r"\[([^,\]]+),\s*([^\]]+)\]", spectrum.meta.get("time", ""))
    seg = re.search(r"segment\s+\d+\s+samples\s*=\s*([0-9.eE+-]+).*?overlap\s+([0-9.eE+-]+)",
                    spectrum.meta.get("window", ""))
    if not (window and seg):
        return None
    return float(window.group(2)) - float(window.group(1)), float(seg.group(1)), float(seg.group(2))


def peakSt(St, P):
    """St of the largest bin above 0, refined by a parabola through the logarithms (as Spectrum.hpp)."""
    k = 1 + int(np.argmax(P[1:]))
    if k < P.size - 1 and np.all(P[k - 1:k + 2] > 0):
        a, b, c = np.log(P[k - 1:k + 2])
        d = a - 2 * b + c
        delta = 0.5 * (a - c) / d if d != 0 else 0.0
        return St[k] + delta * (St[1] - St[0])
    return St[k]


MIN_PSD_PERIODS = 4  # lib/postProcessing/ForceSummary.hpp's minPsdPeriods


def peakResolved(St, peak):
    """Whether a peak at `peak` lies past the lowest bins: a segment holding fewer than 4 of its
    periods shows the window's length, not the shedding (forceSummary's and dfEval's rule)."""
    return peak >= MIN_PSD_PERIODS * (St[1] - St[0])


def isSpectrumFile(path):
    """A psd.dat (columns St, PSD_Cd, PSD_Cl) rather than a force history or a folder."""
    return os.path.isfile(path) and Table(path).has("PSD_Cl")


def plotPsd(args):
    caseDir = args.caseDir
    segment = args.number("segment", None)  # given: Welch here of both histories, this segment
    if segment is not None and not segment > 0:
        raise UsageError(f"option -segment: must be positive, not {segment:g}")
    dfEvalPsd = os.path.join(caseDir, "evaluation", "postProcessing", "forceCoeffs", "spectrum", "psd.dat")
    forceSpectrumPsd = os.path.join(caseDir, "postProcessing", "forceCoeffs", "spectrum", "psd.dat")
    controlledSource = args.get("controlled", None)
    if controlledSource is None:
        if segment is None and os.path.isfile(dfEvalPsd):
            controlledSource = dfEvalPsd
        elif glob.glob(os.path.join(caseDir, "evaluation", "postProcessing", "forceCoeffs", "*", "coefficient.dat")):
            controlledSource = os.path.join(caseDir, "evaluation")
    uncontrolledSource = args.get("uncontrolled", None)
    if uncontrolledSource is None:
        if segment is None and os.path.isfile(forceSpectrumPsd):
            uncontrolledSource = forceSpectrumPsd
        elif os.path.isdir(os.path.join(caseDir, "postProcessing", "forceCoeffs")) or controlledSource is None:
            uncontrolledSource = caseDir

    # What is estimated here uses the controlled spectrum's window length, segment and overlap, so
    # that both are alike; without it, forceSpectrum's defaults over the second half of the history.
    def defaults(history):
        duration = 0.5 * (history.t[-1] - history.t[0])
        return duration, segment or duration / 4.0, 0.5

    spectra = []
    settings = None
    if controlledSource is not None:
        if isSpectrumFile(controlledSource):
            name = "controlled (dfEval)" if controlledSource == dfEvalPsd else "controlled"
            spectra.append(readSpectrum(controlledSource, name))
            settings = segmentOf(spectra[-1])
        else:
            history = ForceHistory(forceFiles(controlledSource))
            settings = defaults(history)
            spectra.append(welchOfHistory(history, *settings, "controlled"))
    if uncontrolledSource is not None:
        if isSpectrumFile(uncontrolledSource):
            name = "uncontrolled (forceSpectrum)" if uncontrolledSource == forceSpectrumPsd else "uncontrolled"
            spectra.insert(0, readSpectrum(uncontrolledSource, name))
        else:
            history = ForceHistory(forceFiles(uncontrolledSource))
            if settings is None:
                settings = defaults(history)
            elif segment is not None:
                settings = (settings[0], segment, settings[2])
            spectra.insert(0, welchOfHistory(history, *settings, "uncontrolled"))

    stMax = args.number("StMax", 2.0)
    fig = figure(11, 4.6)
    axes = fig.subplots(1, 2)
    warnings = []
    for s in spectra:
        colour = UNCONTROLLED if s.label.startswith("uncontrolled") else CONTROLLED
        for ax, P, name in ((axes[0], s.cd, "C_D"), (axes[1], s.cl, "C_L")):
            keep = (P > 0) & (s.St <= stMax * 1.05)
            peak = peakSt(s.St, P)
            if name == "C_L" and not peakResolved(s.St, peak):  # forceSummary's rule, too
                warning = (f"no peak resolved ({s.label.split(' (')[0]}): a segment holds "
                           f"{peak / (s.St[1] - s.St[0]):.2g} periods of it,\nthe lowest bins; a longer window "
                           "or -segment resolves it")
                note(f"psd: {s.label}: {warning}")
                warnings.append("Warning: " + warning)
            ax.semilogy(s.St[keep], P[keep], color=colour, lw=1.2, marker=".", ms=3,
                        label=f"{s.label}; peak St = {peak:.3g}")
            ax.axvline(peak, color=colour, lw=0.7, ls=":")
    ref = spectra[-1]
    for ax, name in ((axes[0], "C_D"), (axes[1], "C_L")):
        ax.set_xlim(0, stMax)
        ax.set_xlabel(r"St $= f D/U_\mathrm{mean}$ [-]")
        ax.set_ylabel(f"PSD of ${name}$ [1/Hz]")
        bins = ", ".join(sorted({f"{sp.St[1] - sp.St[0]:.3g}" for sp in spectra}))
        ax.set_title(f"${name}$ (bin width ΔSt = {bins})")
        top = ax.secondary_xaxis("top", functions=(lambda St: St * ref.UInf / ref.lRef,
                                                   lambda f: f * ref.lRef / ref.UInf))
        top.set_xlabel(f"$f$ [Hz]  ($D$ = {ref.lRef:g} m, $U_\\mathrm{{mean}}$ = {ref.UInf:g} m/s)")
        roomForLegend(ax, 0.12 * len(spectra))
        ax.legend(loc="upper right", fontsize=7.5)
    fig.suptitle(figureTitle(args, "Power spectral density of the force coefficients", caseDir))
    if warnings:  # in the figure, not only on the terminal
        axes[1].text(0.02, 0.02, "\n".join(warnings), transform=axes[1].transAxes, ha="left", va="bottom",
                     fontsize=7, color="tab:red")
    save(fig, args.output("psd"), args.dpi)


# --------------------------------------------------------------------------------------------------
# sweep: a probeSweep's summary against θ (L_III) and N (L_II)
# --------------------------------------------------------------------------------------------------

# (column, the column an older summary has instead or None, y label, where it comes from)
SWEEP_METRICS = [("return", None, "return [-]", "last 10 training episodes"),
                 ("dragReduction", None, "drag reduction [%]", "dfEval"),
                 ("evaluationStdCl", "stdCl", r"std $C_L$ [-]", "dfEval"),
                 ("actuationChange", None, r"mean $|\Delta Q^*|$ between actions [-]", "dfEval")]
SWEEP_AXES = {"L_III": ("theta", r"sensor angle $\theta$ [°]"), "L_II": ("N", r"number of sensors $N$")}


def sweepParameter(summaryPath, name, layout, parameter):
    """θ or N of an entry: from its `parameter` column ("theta 150"), else from the entry's
    constant/sensorProperties (a layout that listed no values has parameter '-')."""
    key = SWEEP_AXES[layout][0]
    m = re.match(rf"{key}\s+([-+0-9.eE]+)$", parameter)
    if m:
        return float(m.group(1))
    entry = os.path.join(os.path.dirname(summaryPath), name)
    m = None
    # the sub-case's, or the one its results folder records (an entry collected from elsewhere)
    for props in (os.path.join(entry, "constant", "sensorProperties"),
                  os.path.join(entry, "results", "settings", "constant", "sensorProperties")):
        try:
            with open(props, encoding="utf-8") as f:
                # block style (`N: 4`) or the flow style probeSweep writes (`{layout: L_II, N: 4}`)
                m = re.search(rf"(?:^|[{{,])\s*{key}\s*:\s*([-+0-9.eE]+)", f.read(), re.M)
            break
        except OSError:
            continue
    return float(m.group(1)) if m else None


def stateLabel(state):
    return "DF" if state == "dynamicFeature" else state


def sweepMetric(t, metric, fallback, source):
    """The values of a metric (NaN where missing) and where they come from; an older summary has the
    fallback column instead (std C_L of the training) or nothing (NaN)."""
    if t.has(metric):
        return t.column(metric), source
    if fallback and t.has(fallback):
        return t.column(fallback), "last 10 training episodes"
    return np.full(len(t), np.nan), None


def plotSweep(args):
    path = args.get("summary", os.path.join(args.caseDir, "sweep", "summary.dat"))
    t = Table(path, text=True)
    t.require("name", "layout", "parameter", "state", "return", "dragReduction")
    if not len(t):
        raise NothingToPlot(f"{path}: no finished entries")
    metrics = [(m, *sweepMetric(t, m, fallback, source), ylabel) for m, fallback, ylabel, source in SWEEP_METRICS]
    names, layouts, parameters, states = t.text("name"), t.text("layout"), t.text("parameter"), t.text("state")
    data = {}        # layout -> state -> parameter value -> row indices
    references = {}  # a layout without θ or N (L_I: the wake probes) -> state -> row indices
    for i, (name, layout, parameter, state) in enumerate(zip(names, layouts, parameters, states)):
        x = sweepParameter(path, name, layout, parameter) if layout in SWEEP_AXES else None
        if x is None:
            references.setdefault(layout, {}).setdefault(state, []).append(i)
            continue
        data.setdefault(layout, {}).setdefault(state, {}).setdefault(x, []).append(i)
    if references:
        note("sweep: " + ", ".join(f"{layout} ({', '.join(stateLabel(s) for s in sorted(byState))})"
                                   for layout, byState in sorted(references.items())) +
             " drawn as horizontal lines (no θ or N to put them against)")
    if not data:
        raise NothingToPlot(f"{path}: no L_III or L_II entries")
    allStates = sorted({s for byState in list(data.values()) + list(references.values()) for s in byState})
    colourOf = {s: GROUP_COLOURS[k % len(GROUP_COLOURS)] for k, s in enumerate(allStates)}
    referenceStyles = ["--", ":", "-."]
    columns = [l for l in ("L_III", "L_II") if l in data]
    if len(columns) == 1:  # the four panels in two rows
        fig = figure(10, 7.5)
        grid = fig.subplots(2, 2).reshape(4, 1)
    else:
        fig = figure(11, 13)
        grid = fig.subplots(len(metrics), 2)
    for c, layout in enumerate(columns):
        key, xlabel = SWEEP_AXES[layout]
        for r, (metric, values, source, ylabel) in enumerate(metrics):
            ax = grid[r, c]
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.set_title(f"{layout}: {ylabel.split(' [')[0]}" + (f" ({source})" if source else ""), fontsize=9)
            if key == "theta":
                ax.set_xticks(np.arange(0, 181, 30))
            else:
                ax.set_xticks(sorted({x for byX in data[layout].values() for x in byX}))
            rows = [i for byX in data[layout].values() for indices in byX.values() for i in indices]
            if not np.isfinite(values[rows]).any():  # none of this layout's entries has it
                ax.text(0.5, 0.5, f"no {metric} in {os.path.basename(path)}\n(entries evaluated before it was recorded)",
                        transform=ax.transAxes, ha="center", va="center", fontsize=8.5, color="0.4")
                continue
            for state, byX in sorted(data[layout].items()):
                xs = np.array(sorted(byX))
                v = [values[byX[x]] for x in xs]
                mean = np.array([a.mean() for a in v])
                lo = mean - np.array([a.min() for a in v])
                hi = np.array([a.max() for a in v]) - mean
                seeds = max(a.size for a in v)
                label = (f"{stateLabel(state)}: mean of {seeds} seeds, bars min–max" if seeds > 1 else stateLabel(state))
                ax.errorbar(xs, mean, yerr=[lo, hi], color=colourOf[state], marker="o", ms=4, capsize=3, lw=1.3,
                            label=label)
                for x, a in zip(xs, v):
                    if a.size > 1:
                        ax.plot(np.full(a.size, x), a, ls="none", marker=".", ms=3, color=colourOf[state], alpha=0.5)
            # The layouts without a θ or N (the 147 wake probes of L_I) as what the sensors are measured against.
            for k, (refLayout, byState) in enumerate(sorted(references.items())):
                for state, rows in sorted(byState.items()):
                    a = values[rows]
                    if not np.isfinite(a).any():
                        continue
                    seeds = f"mean of {a.size} seeds, band min–max" if a.size > 1 else "1 seed"
                    ax.axhline(np.nanmean(a), color=colourOf[state], ls=referenceStyles[k % len(referenceStyles)],
                               lw=1.1, label=f"{refLayout} {stateLabel(state)}: {seeds}")
                    if a.size > 1:
                        ax.axhspan(np.nanmin(a), np.nanmax(a), color=colourOf[state], alpha=0.08, lw=0)
            if metric == "dragReduction":
                ax.axhline(0.0, color="k", lw=0.6)
            if r == 0:  # the same lines in every panel
                ax.legend(loc="best")
    fig.suptitle(figureTitle(args, "Sensor placement sweep"))
    save(fig, args.output("sweep"), args.dpi)


# --------------------------------------------------------------------------------------------------
# policies: evaluated policies of several cases side by side (the lift experiments)
# --------------------------------------------------------------------------------------------------

def policyFolders(spec):
    """-results [LABEL=]PATH: PATH is one finished entry's results folder (with result.dat), a folder of
    them (a reference case's results/), or a glob pattern of either (`results/L_II-DF-seed*`); returns
    the label and the entries' folders, sorted."""
    label, sep, path = spec.partition("=")
    if not sep:  # the case's name for its results/, else the folder's own
        path = spec
        name = os.path.basename(os.path.abspath(path))
        label = os.path.basename(os.path.dirname(os.path.abspath(path))) if name == "results" else name
    entries = []
    for match in sorted(glob.glob(path)) if glob.has_magic(path) else [path]:
        if os.path.isfile(os.path.join(match, "result.dat")):
            entries.append(match)
        else:
            entries += sorted(d for d in glob.glob(os.path.join(match, "*"))
                              if os.path.isfile(os.path.join(d, "result.dat")))
    if not entries:
        raise PlotError(f"{path}: no results folder (a result.dat) in it or under it")
    return label, entries


def readPolicy(entry):
    """dfEval's figures of an entry's final policy (its forceSummary.dat) and the entry's state."""
    t = Table(os.path.join(entry, "forceSummary.dat"), text=True)
    t.require("key", "value")
    values = dict(zip(t.text("key"), t.text("value")))
    for key in ("dragReduction", "stdCl"):
        if key not in values:
            raise PlotError(f"{t.path}: no {key}")
    number = lambda key: float(values.get(key, "nan"))
    result = os.path.join(entry, "result.dat")
    with open(result, encoding="utf-8", errors="replace") as f:
        m = re.search(r"^state:\s*(\S+)", f.read(), re.M)
    if not m:
        raise PlotError(f"{result}: no state")
    return {"state": m.group(1), "dragReduction": number("dragReduction"), "stdCl": number("stdCl"),
            "meanAbsQ": number("meanAbsQstar_jet1"), "meanAbsChange": number("meanAbsChangeQstar_jet1")}


def plotPolicies(args):
    specs = args.list("results")
    if not specs:
        raise UsageError("policies needs at least one -results [LABEL=]PATH")
    groups = {}  # label -> its policies, in the order given
    for spec in specs:
        label, entries = policyFolders(spec)
        groups.setdefault(label, []).extend(readPolicy(e) for e in entries)
    fig = figure(12, 5)
    axes = fig.subplots(1, 2)
    markers = {"dynamicFeature": "o", "vanilla": "s"}
    jets = False
    for k, (label, policies) in enumerate(groups.items()):
        colour = GROUP_COLOURS[k % len(GROUP_COLOURS)]
        states = [s for s in markers if any(p["state"] == s for p in policies)]
        for state in states:
            mine = [p for p in policies if p["state"] == state]
            name = f"{label}, {stateLabel(state)}" if len(states) > 1 or state != "dynamicFeature" else label
            kw = dict(ls="none", marker=markers[state], ms=7, color=colour, alpha=0.85, label=name)
            axes[0].plot([p["stdCl"] for p in mine], [p["dragReduction"] for p in mine], **kw)
            recorded = [p for p in mine if np.isfinite(p["meanAbsQ"]) and np.isfinite(p["meanAbsChange"])]
            jets = jets or bool(recorded)
            axes[1].plot([p["meanAbsQ"] for p in recorded], [p["meanAbsChange"] for p in recorded], **kw)
    uncontrolled = args.number("uncontrolledStdCl", None)
    if uncontrolled is not None:
        axes[0].axvline(uncontrolled, color="k", ls="--", lw=1, label="uncontrolled std $C_L$")
    axes[0].set_xlabel(r"std $C_L$ (dfEval) [-]")
    axes[0].set_ylabel("drag reduction (dfEval) [%]")
    axes[0].set_title("drag against lift, one marker per policy", fontsize=9)
    axes[0].legend(loc="best", fontsize=8)
    axes[1].set_xlabel(r"mean $|Q^*|$ of jet 1 at the actions' ends [-]")
    axes[1].set_ylabel(r"mean $|\Delta Q^*|$ between actions [-]")
    axes[1].set_title("how hard and how abruptly the jets blow", fontsize=9)
    if not jets:
        axes[1].text(0.5, 0.5, "no jet statistics in the forceSummary.dat files\n(entries evaluated before "
                     "dfEval recorded them)", transform=axes[1].transAxes, ha="center", va="center", fontsize=8.5,
                     color="0.4")
    fig.suptitle(figureTitle(args, "Evaluated policies"))
    save(fig, args.output("policies"), args.dpi)


# --------------------------------------------------------------------------------------------------
# vorticity: ω_z of a written time on the mesh
# --------------------------------------------------------------------------------------------------

class Raw:
    """The text inside a pair of parentheses (or the value of a compact `N{value}` list), and where
    it stands in its file's text (for line numbers)."""

    def __init__(self, text, count=None, source=None, start=0):
        self.text, self.count, self.source, self.start = text, count, source, start


FOAM_TOKEN = re.compile(r'\s*(?:("(?:[^"\\]|\\.)*")|([{};()])|([^\s{};()"]+))')


def foamText(path):
    if not os.path.isfile(path):
        if os.path.isfile(path + ".gz"):
            raise PlotError(f"{path}.gz: compressed files are not read (gunzip it, or write with "
                            "writeCompression off)")
        raise PlotError(f"{path}: no such file")
    with open(path, "rb") as f:
        data = f.read()
    text = data.decode("utf-8", errors="replace")
    if re.search(r"\bformat\s+binary\s*;", text[:2000]):
        raise PlotError(f"{path}: binary format is not read (write with writeFormat ascii)")
    # comments out, newlines kept so that positions still give line numbers
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group().count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def lineOf(text, pos):
    return text.count("\n", 0, pos) + 1


def matchingParen(text, pos, path):
    """The position of the ')' closing the '(' at pos."""
    depth = 0
    for m in re.compile(r"[()]").finditer(text, pos):
        depth += 1 if m.group() == "(" else -1
        if depth == 0:
            return m.start()
    raise PlotError(f"{path}:{lineOf(text, pos)}: '(' is never closed")


def parseEntries(text, pos, path, end=None):
    """A dictionary's entries from pos to its closing '}' (or end): key value…; and key { … }."""
    end = len(text) if end is None else end
    entries = {}
    while True:
        m = FOAM_TOKEN.match(text, pos, end)
        if not m or m.end() > end:
            return entries, end
        if m.group(2) == "}":
            return entries, m.end()
        if m.group(2):
            raise PlotError(f"{path}:{lineOf(text, m.start(2))}: unexpected '{m.group(2)}'")
        key = (m.group(1) or m.group(3)).strip('"')
        pos = m.end()
        nxt = FOAM_TOKEN.match(text, pos, end)
        if nxt and nxt.group(2) == "{":
            entries[key], pos = parseEntries(text, nxt.end(), path, end)
            continue
        values = []
        while True:
            v = FOAM_TOKEN.match(text, pos, end)
            if not v:
                if key.startswith("#"):
                    return entries, end
                raise PlotError(f"{path}:{lineOf(text, pos)}: entry '{key}' has no ';'")
            if v.group(2) == ";":
                pos = v.end()
                break
            if v.group(2) == "(":
                close = matchingParen(text, v.start(2), path)
                values.append(Raw(text[v.end():close]))
                pos = close + 1
            elif v.group(2) == "{":  # compact list N{value}
                close = text.find("}", v.end(), end)
                if close < 0 or not values or not values[-1].isdigit():
                    raise PlotError(f"{path}:{lineOf(text, v.start(2))}: entry '{key}': a '{{' that is not "
                                    "a compact list N{value}")
                values.append(Raw(text[v.end():close], count=int(values.pop())))
                pos = close + 1
            elif v.group(2) in (")", "}"):
                raise PlotError(f"{path}:{lineOf(text, v.start(2))}: entry '{key}' has no ';'")
            else:
                values.append(v.group(1) or v.group(3))
                pos = v.end()
            if key.startswith("#"):  # #include and friends: not needed to draw a field
                break
        entries[key] = values


def numbers(raw, path, what):
    try:
        return np.array(raw.replace("(", " ").replace(")", " ").split(), dtype=float)
    except ValueError:
        raise PlotError(f"{path}: {what} holds something that is not a number")


def listFile(path):
    """The list of a polyMesh file (points, faces, owner, neighbour, boundary): (count, Raw)."""
    text = foamText(path)
    header = re.search(r"\bFoamFile\s*\{", text)
    pos = parseEntries(text, header.end(), path)[1] if header else 0
    m = re.compile(r"\s*(\d+)\s*([({])").match(text, pos)
    if not m:
        raise PlotError(f"{path}:{lineOf(text, pos)}: expected the number of entries and a '(' list")
    count = int(m.group(1))
    if m.group(2) == "{":
        close = text.find("}", m.end())
        if close < 0:
            raise PlotError(f"{path}:{lineOf(text, m.start(2))}: '{{' is never closed")
        return count, Raw(text[m.end():close], count=count, source=text, start=m.end())
    close = matchingParen(text, m.start(2), path)
    return count, Raw(text[m.end():close], source=text, start=m.end())


def vectorList(path, count, raw, what):
    if raw.count is not None:  # N{(x y z)}
        v = numbers(raw.text, path, what)
        return np.tile(v.reshape(1, -1), (raw.count, 1))
    v = numbers(raw.text, path, what)
    if v.size != 3 * count:
        raise PlotError(f"{path}: {what} has {v.size / 3:g} vectors, its size says {count}")
    return v.reshape(count, 3)


def labelList(path):
    count, raw = listFile(path)
    if raw.count is not None:
        return np.full(count, int(raw.text))
    v = np.array(raw.text.split(), dtype=np.int64)
    if v.size != count:
        raise PlotError(f"{path}: {v.size} labels, its size says {count}")
    return v


def faceList(path):
    """Faces as a (nFaces, maxPoints) array of point labels padded with their last point, and counts."""
    count, raw = listFile(path)
    tokens = np.array(raw.text.replace("(", " ").replace(")", " ").split(), dtype=np.int64)
    n = int(tokens[0]) if tokens.size else 0
    if tokens.size == count * (n + 1) and np.all(tokens[::n + 1] == n):  # all faces alike (the usual case)
        return tokens.reshape(count, n + 1)[:, 1:], np.full(count, n)
    sizes, starts, i = [], [], 0
    while i < tokens.size:
        sizes.append(int(tokens[i]))
        starts.append(i + 1)
        i += 1 + sizes[-1]
    if len(sizes) != count or i != tokens.size:
        raise PlotError(f"{path}: {len(sizes)} faces, its size says {count}")
    sizes = np.array(sizes)
    width = sizes.max()
    idx = np.array(starts)[:, None] + np.minimum(np.arange(width)[None, :], sizes[:, None] - 1)
    return tokens[idx], sizes


class Mesh2D:
    """A one-cell-thick polyMesh seen from the front: cell polygons, areas, centres, and what ω_z needs."""

    def __init__(self, caseDir):
        folder = os.path.join(caseDir, "constant", "polyMesh")
        nPoints, raw = listFile(os.path.join(folder, "points"))
        self.points = vectorList(os.path.join(folder, "points"), nPoints, raw, "the point list")
        self.faces, self.sizes = faceList(os.path.join(folder, "faces"))
        self.owner = labelList(os.path.join(folder, "owner"))
        self.neighbour = labelList(os.path.join(folder, "neighbour"))
        nFaces, nInternal = self.faces.shape[0], self.neighbour.size
        if self.owner.size != nFaces:
            raise PlotError(f"{os.path.join(folder, 'owner')}: {self.owner.size} owners for {nFaces} faces")
        if self.faces.size and (self.faces.max() >= nPoints or self.faces.min() < 0):
            raise PlotError(f"{os.path.join(folder, 'faces')}: a point label outside 0…{nPoints - 1}")
        boundaryFile = os.path.join(folder, "boundary")
        _, raw = listFile(boundaryFile)
        patches, _ = parseEntries(raw.source, raw.start, boundaryFile, end=raw.start + len(raw.text))
        self.patches = []
        for name, d in patches.items():
            try:
                self.patches.append((name, d["type"][0], int(d["startFace"][0]), int(d["nFaces"][0])))
            except (KeyError, IndexError, ValueError, TypeError):
                raise PlotError(f"{boundaryFile}: patch '{name}' lacks type, nFaces or startFace")
        self.nCells = int(max(self.owner.max(initial=-1), self.neighbour.max(initial=-1))) + 1
        self.nInternal = nInternal

        # face centres and area vectors: S = ½ Σ (p_i − c) × (p_i+1 − c) around the face
        p = self.points[self.faces]
        mask = np.arange(self.faces.shape[1])[None, :] < self.sizes[:, None]
        self.faceCentre = (p * mask[..., None]).sum(axis=1) / self.sizes[:, None]
        nxt = np.take_along_axis(self.faces, (np.arange(self.faces.shape[1])[None, :] + 1) % self.sizes[:, None], 1)
        r0, r1 = p - self.faceCentre[:, None, :], self.points[nxt] - self.faceCentre[:, None, :]
        self.S = 0.5 * (np.cross(r0, r1) * mask[..., None]).sum(axis=1)
        # the front polygon of every cell: the cell's `empty` face with the smaller z
        empty = np.zeros(nFaces, bool)
        for _, kind, start, n in self.patches:
            if kind == "empty":
                empty[start:start + n] = True
        if not empty.any():
            raise PlotError(f"{boundaryFile}: no 'empty' patch: vorticity needs a one-cell-thick 2D mesh")
        ef = np.nonzero(empty)[0]
        ef = ef[np.lexsort((self.faceCentre[ef, 2], self.owner[ef]))]
        first = np.ones(ef.size, bool)
        first[1:] = self.owner[ef][1:] != self.owner[ef][:-1]
        last = np.ones(ef.size, bool)
        last[:-1] = first[1:]
        front, back = ef[first], ef[last]
        if front.size != self.nCells or np.any(front == back):
            raise PlotError(f"{boundaryFile}: {front.size} of {self.nCells} cells have an 'empty' face: "
                            "vorticity needs a one-cell-thick 2D mesh")
        byCell = np.argsort(self.owner[front])
        self.front, back = front[byCell], back[byCell]
        self.inPlane = ~empty
        poly = self.points[self.faces[self.front], :2]
        # centroid of each front polygon (the cell's centre in the plane), by the shoelace formula
        nxt2 = self.points[nxt[self.front], :2]
        cross = (poly[..., 0] * nxt2[..., 1] - nxt2[..., 0] * poly[..., 1]) * mask[self.front]
        area = 0.5 * cross.sum(axis=1)
        safe = np.where(area != 0, area, 1.0)
        self.centre = np.stack([((poly[..., 0] + nxt2[..., 0]) * cross).sum(1),
                                ((poly[..., 1] + nxt2[..., 1]) * cross).sum(1)], axis=1) / (6 * safe[:, None])
        self.polygons = poly
        # the volume of the prism between the front and back faces
        self.V = np.abs(area) * (self.faceCentre[back, 2] - self.faceCentre[self.front, 2])

        # boundary faces point out of their owner; internal ones from owner to neighbour
        d = self.faceCentre[:, :2] - self.centre[self.owner]
        flip = np.einsum("ij,ij->i", self.S[:, :2], d) < 0
        self.S[flip & self.inPlane] *= -1

    def innerPatches(self):
        """Patches inside the bounding box of the mesh (the cylinder and its jets), not its outer walls."""
        lo, hi = self.points.min(axis=0), self.points.max(axis=0)
        tol = 1e-9 * np.max(hi - lo)
        inner = []
        for name, kind, start, n in self.patches:
            if kind == "empty" or n == 0:
                continue
            c = self.faceCentre[start:start + n, :2]
            if np.all((c > lo[:2] + tol) & (c < hi[:2] - tol)):
                inner.append((name, kind, start, n))
        return inner

    def frontEdges(self, start, n):
        """The segments of boundary faces start…start+n−1 in the plane: their two front points."""
        f = self.faces[start:start + n]
        z = self.points[f, 2]
        order = np.argsort(z, axis=1, kind="stable")[:, :2]
        return self.points[np.take_along_axis(f, order, 1), :2]


def readVelocity(path, mesh):
    """(internal U, {patch: face values or None}) of a volVectorField file."""
    text = foamText(path)
    entries, _ = parseEntries(text, 0, path)

    def value(tokens, size, what):
        if tokens and tokens[0] == "uniform" and len(tokens) > 1 and isinstance(tokens[1], Raw):
            v = numbers(tokens[1].text, path, what)
            if v.size != 3:
                raise PlotError(f"{path}: {what} is not a vector")
            return np.tile(v, (size, 1))
        if tokens and tokens[0] == "nonuniform":
            raws = [t for t in tokens if isinstance(t, Raw)]
            if not raws:
                raise PlotError(f"{path}: {what} has no list")
            if raws[0].count is not None:
                v = vectorList(path, raws[0].count, raws[0], what)
            else:
                v = numbers(raws[0].text, path, what)
                if v.size % 3:
                    raise PlotError(f"{path}: {what} is not a list of vectors")
                v = v.reshape(-1, 3)
            if v.shape[0] != size:
                raise PlotError(f"{path}: {what} has {v.shape[0]} values, the mesh has {size}")
            return v
        raise PlotError(f"{path}: {what} is neither 'uniform (…)' nor 'nonuniform List<vector> …'")

    if "internalField" not in entries:
        raise PlotError(f"{path}: no internalField")
    U = value(entries["internalField"], mesh.nCells, "internalField")
    boundary = entries.get("boundaryField", {})
    faces = {}
    for name, kind, start, n in mesh.patches:
        d = boundary.get(name)
        if kind == "empty" or not isinstance(d, dict) or "value" not in d:
            faces[name] = None
        else:
            faces[name] = value(d["value"], n, f"boundaryField {name} value")
    return U, faces


def vorticity(mesh, U, boundaryValues):
    """ω_z per cell by Green–Gauss over the in-plane faces: ω_z V = Σ_f (S_x v_f − S_y u_f), with U_f
    linearly interpolated between the two cells of an internal face (weight from the distances of the
    centres to the face along its normal) and, on a boundary face, the patch's value (else the
    owner's). The `empty` faces have S in z only and add nothing to ω_z."""
    nI = mesh.nInternal
    Uf = U[mesh.owner].copy()
    P, N = mesh.owner[:nI], mesh.neighbour
    n = mesh.S[:nI, :2] / np.linalg.norm(mesh.S[:nI, :2], axis=1, keepdims=True).clip(1e-300)
    dP = np.einsum("ij,ij->i", n, mesh.faceCentre[:nI, :2] - mesh.centre[P])
    dN = np.einsum("ij,ij->i", n, mesh.centre[N] - mesh.faceCentre[:nI, :2])
    wP = np.clip(dN / np.where(dP + dN != 0, dP + dN, 1.0), 0.0, 1.0)[:, None]
    Uf[:nI] = wP * U[P] + (1 - wP) * U[N]
    for name, kind, start, count in mesh.patches:
        if boundaryValues.get(name) is not None:
            Uf[start:start + count] = boundaryValues[name]
    c = np.where(mesh.inPlane, mesh.S[:, 0] * Uf[:, 1] - mesh.S[:, 1] * Uf[:, 0], 0.0)
    circulation = np.bincount(mesh.owner, c, mesh.nCells) - np.bincount(N, c[:nI], mesh.nCells)
    return circulation / mesh.V


def timeFolders(caseDir, field="U"):
    found = []
    for d in os.listdir(caseDir) if os.path.isdir(caseDir) else []:
        if isNumber(d) and os.path.isfile(os.path.join(caseDir, d, field)):
            found.append(d)
    return sorted(found, key=float)


def pickTime(caseDir, wanted, field="U"):
    times = timeFolders(caseDir, field)
    if not times:
        raise PlotError(f"{os.path.join(caseDir, '<time>', field)}: no written time holds the field")
    if wanted in (None, "latestTime"):
        return times[-1]
    for t in times:
        if abs(float(t) - float(wanted)) <= 1e-9 * max(1.0, abs(float(wanted))):
            return t
    raise PlotError(f"{os.path.join(caseDir, wanted, field)}: no such file (written times: {' '.join(times)})")


def defaultVorticityRange(caseDir):
    """5 U/D from the case's force history header (magUInf, lRef): 50 1/s for the paper's cylinder, 5 for a
    cylinder of D = 1; 50 when the case has no force history."""
    try:
        table = Table(forceFiles(caseDir)[0])
    except PlotError:
        return 50.0
    return 5.0 * table.metaNumber("magUInf", 1.0) / table.metaNumber("lRef", 0.1)


def plotVorticity(args):
    caseDir = args.caseDir
    wanted = args.get("time", None)
    if wanted not in (None, "latestTime") and not isNumber(wanted):
        raise UsageError(f"option -time: '{wanted}' is neither a time nor latestTime")
    field = "UMean" if args.has("mean") else "U"  # ω of the mean velocity is the mean ω (ω is linear in U)
    mean = "mean, " if args.has("mean") else ""
    panels = [(caseDir, pickTime(caseDir, wanted, field), mean)]
    if args.has("evaluation"):
        evaluation = os.path.join(caseDir, "evaluation")
        panels[0] = (caseDir, panels[0][1], "uncontrolled, " + mean)
        panels.append((evaluation, pickTime(evaluation, args.get("evaluationTime", None), field),
                       "controlled (evaluation), " + mean))
    limit = args.number("range", defaultVorticityRange(caseDir))
    if not limit > 0:
        raise UsageError(f"option -range: must be positive, not {limit:g}")

    meshes = {}
    fields = []
    for folder, time, what in panels:
        key = os.path.realpath(os.path.join(folder, "constant", "polyMesh"))
        if key not in meshes:
            meshes[key] = Mesh2D(folder)
        mesh = meshes[key]
        U, bf = readVelocity(os.path.join(folder, time, field), mesh)
        fields.append((mesh, vorticity(mesh, U, bf), f"{what}t = {time} s"))

    mesh = fields[0][0]
    lo, hi = mesh.points.min(axis=0), mesh.points.max(axis=0)
    window = args.floats("window", None)
    if window is None:  # the first three channel heights: the near wake
        window = [lo[0], min(hi[0], lo[0] + 3 * (hi[1] - lo[1])), lo[1], hi[1]]
    elif len(window) == 2:
        window = window + [lo[1], hi[1]]
    if len(window) != 4 or not (window[1] > window[0] and window[3] > window[2]):
        raise UsageError("option -window: X0,X1 or X0,X1,Y0,Y1 with X1 > X0 and Y1 > Y0")
    x0, x1, y0, y1 = window
    aspect = (y1 - y0) / (x1 - x0)
    width = 10.0
    fig = figure(width, len(fields) * (width * 0.86 * aspect + 0.55) + 1.1)
    axes = np.atleast_1d(fig.subplots(len(fields), 1, sharex=True))
    norm = Normalize(-limit, limit)
    for ax, (m, omega, label) in zip(axes, fields):
        inside = ((m.centre[:, 0] > x0 - 0.1 * (x1 - x0)) & (m.centre[:, 0] < x1 + 0.1 * (x1 - x0))
                  & (m.centre[:, 1] > y0 - 0.1 * (y1 - y0)) & (m.centre[:, 1] < y1 + 0.1 * (y1 - y0)))
        cells = PolyCollection(m.polygons[inside], array=omega[inside], cmap="RdBu_r", norm=norm,
                               linewidths=0, antialiaseds=False)
        ax.add_collection(cells)
        for k, (name, kind, start, n) in enumerate(m.innerPatches()):
            colour = "k" if kind == "wall" else GROUP_COLOURS[(k + 2) % len(GROUP_COLOURS)]
            ax.add_collection(LineCollection(m.frontEdges(start, n), colors=colour,
                                             linewidths=1.0 if kind == "wall" else 2.5, label=name))
        ax.set_facecolor("0.7")  # what is not a cell (the cylinder) is grey
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.grid(False)
        ax.set_ylabel(r"$y$ [m]")
        ax.set_title(label, fontsize=10, loc="left")
        ax.legend(loc="upper right", fontsize=7.5, framealpha=0.8)
    axes[-1].set_xlabel(r"$x$ [m]")
    bar = fig.colorbar(cells, ax=list(axes), orientation="horizontal", extend="both", shrink=0.6, aspect=40)
    bar.set_label(rf"$\omega_z$ [1/s] (clipped at ±{limit:g})")
    fig.suptitle(figureTitle(args, "Vorticity", caseDir))
    save(fig, args.output("vorticity"), args.dpi)


# --------------------------------------------------------------------------------------------------
# all: every plot the case allows
# --------------------------------------------------------------------------------------------------

def plotAll(args):
    caseDir = args.caseDir
    folder = args.get("output", os.path.join(caseDir, "plots"))
    j = lambda *p: os.path.join(caseDir, *p)
    hasHistory = bool(glob.glob(j("postProcessing", "forceCoeffs", "*", "coefficient.dat")))
    hasEvaluation = bool(glob.glob(j("evaluation", "postProcessing", "forceCoeffs", "*", "coefficient.dat")))
    hasMesh = os.path.isfile(j("constant", "polyMesh", "faces"))
    plan = [
        ("learning", os.path.isfile(j("training", "learningCurve.dat"))
         or bool(glob.glob(j("sweep", "*", "training", "learningCurve.dat")))
         or bool(glob.glob(j("sweep", "*", "results", "learningCurve.dat"))),
         "no training/learningCurve.dat and no sweep/*/training/ or sweep/*/results/learningCurve.dat", {}),
        ("forces", hasHistory or hasEvaluation, "no postProcessing/forceCoeffs history", {}),
        ("psd", hasHistory or os.path.isfile(j("evaluation", "postProcessing", "forceCoeffs", "spectrum", "psd.dat")),
         "no force history and no evaluation spectrum", {}),
        ("sweep", os.path.isfile(j("sweep", "summary.dat")), "no sweep/summary.dat", {}),
        ("vorticity", hasMesh and bool(timeFolders(caseDir)), "no constant/polyMesh or no written U",
         {"evaluation": ""} if hasMesh and timeFolders(j("evaluation")) and os.path.isfile(
             j("evaluation", "constant", "polyMesh", "faces")) else {}),
    ]
    failed = []
    for name, possible, why, extra in plan:
        if not possible:
            note(f"all: {name}: skipped ({why})")
            continue
        sub = Arguments(name, {"case": caseDir, "output": os.path.join(folder, name + ".png"),
                               "dpi": str(args.dpi), **({"title": args.get("title", "")} if args.has("title") else {}),
                               **extra})
        try:
            PLOTS[name][0](sub)
        except NothingToPlot as e:
            note(f"all: {name}: skipped ({e})")
        except PlotError as e:
            print(f"{PROGRAM}: error: {name}: {e}", file=sys.stderr, flush=True)
            failed.append(name)
    if failed:
        raise PlotError(f"all: {len(failed)} plot(s) failed: {' '.join(failed)}")


# --------------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------------

COMMON = [("case", "DIR", "case folder (default: the current folder)"),
          ("output", "FILE", "the figure (default: <case>/plots/<plot>.png; .png, .pdf or .svg)"),
          ("dpi", "N", "resolution of a PNG (default: 150)"),
          ("title", "TEXT", "the figure's title (default: what it shows — the case folder)")]

PLOTS = {
    "learning": (plotLearning, "Learning curves: return, mean C_D and std C_L against the episode, with the "
                 "deterministic evaluations; the agent's diagnostics (SAC or PPO) into <output>Diagnostics.png.", [
        ("curve", "[LABEL=]PATH", "a learningCurve.dat, a training case, or a probeSweep case / its sweep/ "
         "folder (all entries, grouped by name without -seed<k>); repeat it; runs of one LABEL are one "
         "curve with a band (default: the case's training/ or sweep/)"),
        ("average", "N", "moving average over the last N episodes (default: 10; 1: none)"),
        ("band", "minmax|std", "band of a group of runs: min–max or ±1 std of the smoothed runs (default: minmax)")]),
    "forces": (plotForces, "C_D and C_L against time with and without control, and the jets' Q*.", [
        ("controlled", "FILE|DIR", "controlled history (default: <case>/evaluation/postProcessing/forceCoeffs)"),
        ("uncontrolled", "FILE|DIR", "uncontrolled history (default: <case>/postProcessing/forceCoeffs)"),
        ("from", "T", "start of the time window (default: the controlled history's first time; "
         "without one, the middle of the uncontrolled history)"),
        ("to", "T", "end of the time window (default: its last time)"),
        ("lead", "T", "uncontrolled time shown before the control starts (default: a fifth of the window)")]),
    "psd": (plotPsd, "Power spectral density of C_D and C_L against St, with and without control.", [
        ("controlled", "FILE", "psd.dat of the controlled run (default: dfEval's "
         "<case>/evaluation/postProcessing/forceCoeffs/spectrum/psd.dat)"),
        ("uncontrolled", "FILE|DIR", "a psd.dat, or a history to take Welch's estimate of (default: "
         "forceSpectrum's <case>/postProcessing/forceCoeffs/spectrum/psd.dat, else that history)"),
        ("segment", "T", "Welch's estimate here of both histories with segments of T s, instead of "
         "reading psd.dat files"),
        ("StMax", "S", "upper end of the St axis (default: 2)")]),
    "sweep": (plotSweep, "A probeSweep's results against θ (L_III) and N (L_II), per state.", [
        ("summary", "FILE", "the sweep's table (default: <case>/sweep/summary.dat)")]),
    "policies": (plotPolicies, "Evaluated policies of several cases: drag reduction against std C_L, and the "
                 "jets' mean |Q*| against their change between actions, one marker per policy.", [
        ("results", "[LABEL=]PATH", "a finished entry's results folder or a case's results/ (all its entries); "
         "repeat it; the entries of one LABEL share a colour, DF and vanilla their marker"),
        ("uncontrolledStdCl", "S", "the uncontrolled flow's std C_L, drawn as a line")]),
    "vorticity": (plotVorticity, "Vorticity ω_z of a written time on the mesh's cells.", [
        ("time", "T", "the written time (default: latestTime)"),
        ("mean", None, "the time average: ω of UMean, which the fieldAverage function object writes"),
        ("evaluation", None, "a second panel: <case>/evaluation at its latest time (the controlled flow)"),
        ("evaluationTime", "T", "the evaluation's time for -evaluation (default: latestTime)"),
        ("range", "W", "colour scale ±W 1/s; beyond it the colour saturates (default: 5 magUInf/lRef of the "
                        "force history, 50 without one)"),
        ("window", "X0,X1[,Y0,Y1]", "the part of the domain drawn, in m (default: the first three "
         "channel heights)")]),
    "all": (plotAll, "Every plot the case's files allow, into <case>/plots/ (-output: another folder).", []),
}


class Arguments:
    def __init__(self, plot, values):
        self.plot = plot
        self.values = values
        self.caseDir = self.get("case", ".")
        self.dpi = self.integer("dpi", 150, minimum=10)

    def has(self, name):
        return name in self.values

    def get(self, name, default):
        v = self.values.get(name, default)
        return v[-1] if isinstance(v, list) else v

    def list(self, name):
        v = self.values.get(name, [])
        return v if isinstance(v, list) else [v]

    def number(self, name, default):
        if name not in self.values:
            return default
        text = self.get(name, "")
        try:
            value = float(text)
        except ValueError:
            raise UsageError(f"option -{name}: '{text}' is not a number")
        if not math.isfinite(value):
            raise UsageError(f"option -{name}: '{text}' is not a finite number")
        return value

    def integer(self, name, default, minimum):
        value = self.number(name, default)
        if value != int(value) or value < minimum:
            raise UsageError(f"option -{name}: needs a whole number ≥ {minimum}, not '{self.get(name, '')}'")
        return int(value)

    def floats(self, name, default):
        if name not in self.values:
            return default
        try:
            return [float(v) for v in self.get(name, "").replace(",", " ").split()]
        except ValueError:
            raise UsageError(f"option -{name}: '{self.get(name, '')}' is not a list of numbers")

    def choice(self, name, default, choices):
        value = self.get(name, default)
        if value not in choices:
            raise UsageError(f"option -{name}: '{value}' is not one of: {', '.join(choices)}")
        return value

    def output(self, plot):
        path = self.get("output", os.path.join(self.caseDir, "plots", plot + ".png"))
        if os.path.splitext(path)[1].lower() not in (".png", ".pdf", ".svg"):
            raise UsageError(f"option -output: '{path}' should end in .png, .pdf or .svg")
        return path


def usage(plot=None):
    if plot is None:
        print(__doc__.strip())
        print("\nPlots:")
        for name, (_, description, _) in PLOTS.items():
            print(f"  {name:<10} {description}")
        return
    _, description, options = PLOTS[plot]
    print(f"Usage: {PROGRAM} {plot} [OPTIONS]\n\n{description}\n\nOptions:")
    for name, meta, text in COMMON + options + [("help", None, "print this and exit")]:
        print(f"  {('-' + name + (' ' + meta if meta else '')):<24} {text}")


def parse(argv):
    if not argv or argv[0].lstrip("-") in ("help", "h"):
        usage()
        return None
    plot = argv[0]
    if plot not in PLOTS:
        raise UsageError(f"unknown plot '{plot}' (valid: {', '.join(PLOTS)}; see -help)")
    options = {name: meta for name, meta, _ in COMMON + PLOTS[plot][2]}
    values = {}
    i = 1
    while i < len(argv):
        a = argv[i]
        name = a[2:] if a.startswith("--") else a[1:] if a.startswith("-") else None
        if name in ("help", "h"):
            usage(plot)
            return None
        if name not in options:
            raise UsageError(f"unknown option '{a}' for {plot} (see {PROGRAM} {plot} -help)")
        if options[name] is None:
            values[name] = ""
        else:
            if i + 1 >= len(argv):
                raise UsageError(f"option -{name} needs a value ({options[name]})")
            i += 1
            values.setdefault(name, []).append(argv[i])
        i += 1
    args = Arguments(plot, values)
    for name, meta in options.items():  # numbers are checked before any file is read
        if meta in ("T", "W", "S", "N") and name in values:
            args.number(name, None)
    return args


def main(argv):
    try:
        args = parse(argv)
        if args is None:
            return 0
        missing = loadLibraries()
        if missing:
            raise PlotError(missing)
        if not os.path.isdir(args.caseDir):
            raise PlotError(f"{args.caseDir}: no such case folder")
        PLOTS[args.plot][0](args)
        return 0
    except UsageError as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        return 2
    except PlotError as e:
        print(f"{PROGRAM}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
    except Exception as e:  # a bug, not bad input: still one line, unless asked for the traceback
        if os.environ.get("DFPLOT_DEBUG"):
            raise
        print(f"{PROGRAM}: unexpected error: {type(e).__name__}: {e} (DFPLOT_DEBUG=1 shows where)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
