"""Small case folders for dfPlotTest.py, in the project's file formats: learning curves, force
histories (a shedding-like C_L at St = 0.3, then a controlled one with Q*), a dfEval spectrum, a
probeSweep summary, and a stretched Cartesian polyMesh with an obstacle carrying a rigid rotation.

    /usr/bin/python3 fixtures.py DIR     # writes DIR/trained, DIR/sweepCase, DIR/box to try dfPlot on
"""
import math
import os
import sys

import numpy as np

CD_BASELINE = 3.19
SHEDDING = 3.0  # Hz: St = 0.3 with D = 0.1, U = 1


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def replaceLine(path, number, text):
    """Replaces line `number` (from 1) of a file."""
    lines = read(path).split("\n")
    lines[number - 1] = text
    write(path, "\n".join(lines))


def learningCurve(path, episodes, seed, gain):
    """dfTrain's learningCurve.dat: a return rising to `gain`, C_D falling with it, noise by seed."""
    rng = np.random.default_rng(seed)
    rows = ["# DF-DRL training (dfTrain): one row per episode",
            "# dragReduction = 100 (1 - Cd / Cd_baseline); stdCl from the time steps of the episode",
            "# episode\tenvironment\tenvSteps\treturn\tCd\tCl\tstdCl\tmeanAbsCl\tdragReduction\twallTime"]
    for e in range(episodes):
        progress = 1 - math.exp(-e / (0.2 * episodes))
        ret = -15 + (15 + gain) * progress + rng.normal(0, 2)
        cd = CD_BASELINE - 0.012 * (ret + 15) / 2
        stdCl = 1.5 - 0.6 * progress + rng.normal(0, 0.05)
        dr = 100 * (1 - cd / CD_BASELINE)
        rows.append(f"{e}\t{e % 2}\t{200 * (e // 2 + 1)}\t{ret:.6f}\t{cd:.7f}\t{rng.normal(0, 0.05):.6f}\t"
                    f"{stdCl:.6f}\t{0.8 * stdCl:.6f}\t{dr:.5f}\t{36.6 * (e // 2 + 1):.1f}")
    write(path, "\n".join(rows) + "\n")


def evaluationCurve(path, episodes, every, seed, gain):
    """dfTrain's evaluation.dat: deterministic evaluations after every `every` episodes."""
    rng = np.random.default_rng(seed)
    rows = ["# DF-DRL training (dfTrain): deterministic evaluations",
            "# episodes\tenvSteps\treturn\tCd\tCl\tstdCl\tmeanAbsCl\tdragReduction\twallTime"]
    for e in range(every, episodes + 1, every):
        progress = 1 - math.exp(-e / (0.2 * episodes))
        ret = -15 + (15 + gain) * progress + rng.normal(0, 0.5)
        cd = CD_BASELINE - 0.012 * (ret + 15) / 2
        rows.append(f"{e}\t{100 * e}\t{ret:.6f}\t{cd:.7f}\t0.01\t{1.5 - 0.7 * progress:.6f}\t0.9\t"
                    f"{100 * (1 - cd / CD_BASELINE):.5f}\t{36.6 * e:.1f}")
    write(path, "\n".join(rows) + "\n")


def diagnostics(path, episodes, seed):
    """dfTrain's diagnostics.dat: SAC's losses, mean Q, alpha, entropy and gradient norms per episode."""
    rng = np.random.default_rng(seed)
    rows = ["# DF-DRL training (dfTrain): SAC diagnostics",
            "# episode\tenvironment\tenvSteps\tupdates\tcriticLoss1\tcriticLoss2\tactorLoss\tmeanQ\talpha\t"
            "entropy\tcriticGradNorm1\tcriticGradNorm2\tactorGradNorm"]
    for e in range(5, episodes):
        decay = math.exp(-e / (0.3 * episodes))
        loss = 0.01 + decay * rng.uniform(0.5, 1.5)
        q = -20 * decay + rng.normal(0, 0.3)
        rows.append(f"{e}\t{e % 2}\t{100 * (e + 1)}\t100\t{loss:.6g}\t{1.1 * loss:.6g}\t{-q:.6g}\t{q:.6g}\t"
                    f"{0.2 * decay + 0.01:.6g}\t{-1 + decay:.6g}\t{2 * loss:.6g}\t{2.2 * loss:.6g}\t{0.5 + decay:.6g}")
    write(path, "\n".join(rows) + "\n")


def ppoDiagnostics(path, episodes, seed):
    """dfTrain's diagnostics.dat of a PPO training: its losses, entropy, KL, clip fraction and gradient norms."""
    rng = np.random.default_rng(seed)
    rows = ["# DF-DRL training (dfTrain): PPO diagnostics, one row per episode that updated the agent:",
            "# episode\tenvironment\tenvSteps\tupdates\tpolicyLoss\tvalueLoss\tentropy\tapproxKl\t"
            "clipFraction\tactorGradNorm\tvalueGradNorm"]
    for e in range(4, episodes, 4):  # one update per rollout of four episodes
        decay = math.exp(-e / (0.3 * episodes))
        rows.append(f"{e}\t0\t{100 * (e + 1)}\t1\t{-0.01 * rng.uniform(0.5, 1.5):.6g}\t{decay + 0.05:.6g}\t"
                    f"{1.4 * decay:.6g}\t{0.01 * rng.uniform(0.5, 1.5):.6g}\t{0.1 * rng.uniform():.6g}\t"
                    f"{0.5 + decay:.6g}\t{2 * decay + 0.1:.6g}")
    write(path, "\n".join(rows) + "\n")


def coefficients(path, t0, t1, dt, controlled):
    """coefficient.dat of the forceCoeffs function object, with Q* of two jets."""
    t = t0 + dt * np.arange(int(round((t1 - t0) / dt)) + 1)
    phase = 2 * np.pi * SHEDDING * t
    if controlled:
        fade = np.exp(-(t - t0) / 0.1)
        cl = (0.3 + 0.7 * fade) * np.sin(phase) + 0.1 * np.sin(7 * phase)
        cd = CD_BASELINE - 0.2 * (1 - fade) + 0.01 * np.sin(2 * phase)
        q = 0.05 * np.sign(np.sin(phase + 0.5)) * (1 - fade)
    else:
        cl = np.sin(phase)
        cd = CD_BASELINE + 0.03 * np.sin(2 * phase)
        q = 0 * t
    header = ["# Force coefficients", "# patches : (cylinder jet1 jet2)", "# dragDir : (1 0 0)",
              "# liftDir : (0 1 0)", "# magUInf : 1", "# lRef    : 0.1", "# Aref    : 0.001", "# rho     : 1", "# ",
              "# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v\tQstar_jet1\tQstar_jet2"]
    rows = [f"{a:.10g}\t{b:.10g}\t{c:.10g}\t{0.8 * b:.10g}\t{0.2 * b:.10g}\t{0.9 * c:.10g}\t{0.1 * c:.10g}\t"
            f"{-d:.10g}\t{d:.10g}" for a, b, c, d in zip(t, cd, cl, q)]
    write(path, "\n".join(header + rows) + "\n")


def spectrum(path, t0, t1):
    """dfEval's psd.dat: header with the window, then f St PSD_Cd PSD_Cl (a peak at St 0.3)."""
    f = 3.2 * np.arange(40)
    St = f * 0.1
    cd = 1e-6 + 1e-4 * np.exp(-((St - 0.6) / 0.1) ** 2)
    cl = 1e-4 + 1e-2 * np.exp(-((St - 0.3) / 0.1) ** 2)
    header = ["# Power spectral density of the force coefficients (Welch)", "# source  : fixture",
              f"# time    : [{t0:g}, {t1:g}], 501 samples, dt = 0.001",
              "# window  : Hann (periodic), segment 250 samples = 0.25, overlap 0.5, 3 segments, mean removed per segment",
              "# scaling : one-sided density [1/frequency], sum(PSD) df = variance", "# lRef    : 0.1",
              "# magUInf : 1", "# St(Cl)  : 0.3", "# St(Cd)  : 0.6", "# ", "# f\tSt\tPSD_Cd\tPSD_Cl"]
    write(path, "\n".join(header + [f"{a:g}\t{b:g}\t{c:.10g}\t{d:.10g}" for a, b, c, d in zip(f, St, cd, cl)]) + "\n")


def trainingCase(root, name="trained"):
    """A trained case: its learning curve with evaluations and diagnostics, the stored uncontrolled run to
    t = 2, dfEval's run to 2.5."""
    case = os.path.join(root, name)
    learningCurve(os.path.join(case, "training", "learningCurve.dat"), 60, 0, 15)
    evaluationCurve(os.path.join(case, "training", "evaluation.dat"), 60, 10, 0, 15)
    diagnostics(os.path.join(case, "training", "diagnostics.dat"), 60, 0)
    coefficients(os.path.join(case, "postProcessing", "forceCoeffs", "0", "coefficient.dat"), 0, 2, 1e-3, False)
    evaluation = os.path.join(case, "evaluation", "postProcessing", "forceCoeffs")
    coefficients(os.path.join(evaluation, "2", "coefficient.dat"), 2, 2.5, 1e-3, True)
    spectrum(os.path.join(evaluation, "spectrum", "psd.dat"), 2.25, 2.5)
    return case


def sweepCase(root, collected=False):
    """A probeSweep case: sweep/<entry>/training/learningCurve.dat and sweep/summary.dat, L_III at three
    θ and L_II at two N (N 8 listed as '-', its N in the entry's sensorProperties, in the flow style
    probeSweep writes), DF and vanilla, three seeds each. collected: the entries hold only their
    results/ folders (learning curves, settings/constant/sensorProperties), as probeSweep -collect finds
    them when they were run elsewhere."""
    case = os.path.join(root, "collectedSweepCase" if collected else "sweepCase")
    # The collected case has the summary of a probeSweep before 2026-12-24 (no dfEval lift or actuation
    # columns); the other one today's, with L_I entries (no θ or N: drawn as reference lines) and one
    # entry evaluated before the actuation was recorded (nan).
    header = "# name\tlayout\tparameter\tstate\tseed\tmeanCd\treturn\tstdCl\tdragReduction"
    if not collected:
        header += "\tevaluationMeanCl\tevaluationStdCl\tactuationChange"
    rows = ["# probeSweep summary: over the last 10 training episodes meanCd, return, stdCl; then dfEval's", header]
    layouts = [("L_III", f"theta {th}", f"-theta{th}") for th in (0, 90, 180)] + [("L_II", "N 4", "-N4"), ("L_II", "-", "")]
    if not collected:
        layouts.append(("L_I", "-", ""))
    for layout, parameter, suffix in layouts:
        for state, tag, gain in (("dynamicFeature", "DF", 15), ("vanilla", "vanilla", 8)):
            for seed in range(3):
                name = f"{layout}{suffix}-{tag}-seed{seed}"
                curve = os.path.join(case, "sweep", name, "results" if collected else "training", "learningCurve.dat")
                learningCurve(curve, 30, hash((name, seed)) % 1000, gain + seed)
                if tag == "DF":  # the newer trainings: with evaluations and diagnostics
                    evaluationCurve(os.path.join(os.path.dirname(curve), "evaluation.dat"), 30, 5, seed, gain + seed)
                    diagnostics(os.path.join(os.path.dirname(curve), "diagnostics.dat"), 30, seed)
                if parameter == "-" and layout == "L_II":
                    write(os.path.join(case, "sweep", name, *(("results", "settings") if collected else ()), "constant",
                                       "sensorProperties"), "# written by probeSweep\n{layout: L_II, N: 8}\n")
                ret = gain + seed - 3 * (parameter == "theta 0")
                cd = CD_BASELINE - 0.012 * (ret + 15) / 2
                rows.append(f"{name}\t{layout}\t{parameter}\t{state}\t{seed}\t{cd:.6g}\t{ret:.6g}\t{0.9 - 0.01 * ret:.6g}"
                            f"\t{100 * (1 - cd / CD_BASELINE):.4g}")
                if not collected:
                    change = "nan" if (layout, seed) == ("L_III", 0) else f"{0.02 * ret:.6g}"
                    rows[-1] += f"\t{0.1 * (seed - 1):.6g}\t{0.8 - 0.02 * ret:.6g}\t{change}"
    write(os.path.join(case, "sweep", "summary.dat"), "\n".join(rows) + "\n")
    return case


# ---- a polyMesh ------------------------------------------------------------------------------------

NX, NY, LX, LY, DZ = 24, 10, 1.0, 0.4, 0.01
OBSTACLE = (range(6, 9), range(4, 6))  # the cells (i, j) left out: an inner wall patch around them


def nodes():
    r = 1.08  # stretched in x, so that the face interpolation weights are not all ½
    x = LX * (r ** np.arange(NX + 1) - 1) / (r ** NX - 1)
    return x, np.linspace(0, LY, NY + 1)


def boxVolume():
    x, y = nodes()
    hole = (x[OBSTACLE[0][-1] + 1] - x[OBSTACLE[0][0]]) * (y[OBSTACLE[1][-1] + 1] - y[OBSTACLE[1][0]])
    return (LX * LY - hole) * DZ


def header(cls, location, obj, note=""):
    return ("/*--------------------------------*- C++ -*----------------------------------*\\\n"
            "  dfdrl test fixture\n\\*---------------------------------------------------------------------------*/\n"
            f"FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       {cls};\n"
            + (f"    note        \"{note}\";\n" if note else "")
            + f"    location    \"{location}\";\n    object      {obj};\n}}\n"
            "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n")


def boxMesh(case, omega=1.0):
    """A stretched NX × NY × 1 mesh of [0, LX] × [0, LY] with the OBSTACLE cells left out (patch
    `obstacle`), with 1/U = Ω (−(y − 0.2), x − 0.3, 0), a rigid rotation (ω_z = 2Ω), and 2/U a row of
    counter-rotating cells (something to look at)."""
    x, y = nodes()
    active = np.ones((NX, NY), bool)
    for i in OBSTACLE[0]:
        for j in OBSTACLE[1]:
            active[i, j] = False
    cellId = -np.ones((NX, NY), int)  # -1: not a cell
    order = [(i, j) for j in range(NY) for i in range(NX) if active[i, j]]  # cells numbered i fastest
    for k, (i, j) in enumerate(order):
        cellId[i, j] = k
    pid = lambda i, j, k: k * (NX + 1) * (NY + 1) + j * (NX + 1) + i
    points = [(x[i], y[j], k * DZ) for k in (0, 1) for j in range(NY + 1) for i in range(NX + 1)]

    def rotation(px, py):
        return (-omega * (py - 0.2), omega * (px - 0.3), 0.0)

    def cells(px, py):
        k = 2 * np.pi / LY
        return (np.sin(k * px) * np.cos(k * py / 2), -2 * np.cos(k * px) * np.sin(k * py / 2), 0.0)

    internal, boundary = [], {"inlet": [], "outlet": [], "walls": [], "obstacle": []}

    def place(a, b, plus, centre, patchA, patchB):
        """The face between cell a (−1: none) on its negative side and cell b; `plus` points from a
        to b. A face with one cell is a boundary face pointing out of it, on the outer patch of its
        side or else the obstacle's."""
        if a >= 0 and b >= 0:
            internal.append((a, b, plus))
        elif a >= 0:
            boundary[patchB or "obstacle"].append((a, plus, centre))
        elif b >= 0:
            boundary[patchA or "obstacle"].append((b, plus[::-1], centre))

    for i in range(NX + 1):  # x-faces at node column i, between cells (i − 1, j) and (i, j)
        for j in range(NY):
            place(cellId[i - 1, j] if i > 0 else -1, cellId[i, j] if i < NX else -1,
                  [pid(i, j, 0), pid(i, j + 1, 0), pid(i, j + 1, 1), pid(i, j, 1)], (x[i], 0.5 * (y[j] + y[j + 1])),
                  "inlet" if i == 0 else None, "outlet" if i == NX else None)
    for j in range(NY + 1):  # y-faces at node row j, between cells (i, j − 1) and (i, j)
        for i in range(NX):
            place(cellId[i, j - 1] if j > 0 else -1, cellId[i, j] if j < NY else -1,
                  [pid(i, j, 0), pid(i, j, 1), pid(i + 1, j, 1), pid(i + 1, j, 0)], (0.5 * (x[i] + x[i + 1]), y[j]),
                  "walls" if j == 0 else None, "walls" if j == NY else None)
    internal.sort(key=lambda f: (f[0], f[1]))  # upper-triangular order
    front = [(cellId[i, j], [pid(i, j, 0), pid(i, j + 1, 0), pid(i + 1, j + 1, 0), pid(i + 1, j, 0)]) for i, j in order]
    back = [(cellId[i, j], [pid(i, j, 1), pid(i + 1, j, 1), pid(i + 1, j + 1, 1), pid(i, j + 1, 1)]) for i, j in order]

    faces = [f for _, _, f in internal]
    owner = [o for o, _, _ in internal]
    patches = []
    for name in ("inlet", "outlet", "walls", "obstacle"):
        patches.append((name, "wall" if name in ("walls", "obstacle") else "patch", len(faces), len(boundary[name])))
        faces += [f for _, f, _ in boundary[name]]
        owner += [o for o, _, _ in boundary[name]]
    patches.append(("frontAndBack", "empty", len(faces), 2 * len(order)))
    faces += [f for _, f in front] + [f for _, f in back]
    owner += [o for o, _ in front] + [o for o, _ in back]

    mesh = os.path.join(case, "constant", "polyMesh")
    note = f"nPoints:{len(points)}  nCells:{len(order)}  nFaces:{len(faces)}  nInternalFaces:{len(internal)}"
    write(os.path.join(mesh, "points"), header("vectorField", "constant/polyMesh", "points")
          + f"{len(points)}\n(\n" + "".join(f"({a:.17g} {b:.17g} {c:.17g})\n" for a, b, c in points) + ")\n")
    write(os.path.join(mesh, "faces"), header("faceList", "constant/polyMesh", "faces")
          + f"{len(faces)}\n(\n" + "".join(f"4({' '.join(map(str, f))})\n" for f in faces) + ")\n")
    write(os.path.join(mesh, "owner"), header("labelList", "constant/polyMesh", "owner", note)
          + f"{len(owner)}\n(\n" + "".join(f"{o}\n" for o in owner) + ")\n")
    write(os.path.join(mesh, "neighbour"), header("labelList", "constant/polyMesh", "neighbour", note)
          + f"{len(internal)}\n(\n" + "".join(f"{n}\n" for _, n, _ in internal) + ")\n")
    write(os.path.join(mesh, "boundary"), header("polyBoundaryMesh", "constant/polyMesh", "boundary")
          + f"{len(patches)}\n(\n" + "".join(f"    {n}\n    {{\n        type            {t};\n        nFaces          "
                                              f"{c};\n        startFace       {s};\n    }}\n" for n, t, s, c in patches)
          + ")\n")

    vec = lambda v: f"({v[0]:.17g} {v[1]:.17g} {v[2]:.17g})"
    for time, U in (("1", rotation), ("2", cells)):
        inside = "".join(vec(U(0.5 * (x[i] + x[i + 1]), 0.5 * (y[j] + y[j + 1]))) + "\n" for i, j in order)
        field = header("volVectorField", time, "U") + "dimensions      [0 1 -1 0 0 0 0];\n\n"
        field += f"internalField   nonuniform List<vector>\n{len(order)}\n(\n{inside});\n\nboundaryField\n{{\n"
        for name in ("inlet", "outlet", "walls", "obstacle"):
            values = "".join(vec(U(*c)) + "\n" for _, _, c in boundary[name])
            field += (f"    {name}\n    {{\n        type            fixedValue;\n        value           nonuniform "
                      f"List<vector> \n{len(boundary[name])}\n(\n{values})\n;\n    }}\n")
        field += "    frontAndBack\n    {\n        type            empty;\n    }\n}\n// ******** //\n"
        write(os.path.join(case, time, "U"), field)


def boxCase(root, omega=1.0):
    case = os.path.join(root, "box")
    boxMesh(case, omega)
    return case


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    boxMesh(trainingCase(out))
    sweepCase(out)
    boxCase(out, 5.0)
    print(f"wrote {out}/trained, {out}/sweepCase, {out}/box")
