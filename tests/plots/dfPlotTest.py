"""Tests of dfPlot (applications/utilities/dfPlot): every plot on small files written here, each PNG
checked (signature, size, not blank); bad input gives exit status 1 and one line naming the file; the
vorticity of a rigid rotation on a stretched mesh is exactly 2Ω.

ctest runs one method per test (tests/CMakeLists.txt):  /usr/bin/python3 dfPlotTest.py DfPlotTest.test_…
with DFPLOT=build/bin/dfPlot. Without matplotlib the file exits with 77, which ctest counts as skipped.
The fixtures (fixtures.py) also make a demonstration case:  /usr/bin/python3 fixtures.py DIR
"""
import importlib.machinery
import importlib.util
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

if importlib.util.find_spec("matplotlib") is None or importlib.util.find_spec("numpy") is None:
    print(f"skipped: no matplotlib or numpy for {sys.executable} (etc/install-dependencies.sh)")
    sys.exit(77)
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fixtures  # noqa: E402

DFPLOT = os.environ.get("DFPLOT", os.path.join(os.path.dirname(__file__), "../../build/bin/dfPlot"))


def loadDfPlot():
    """dfPlot as a module, for its numerics (it has no .py suffix in build/bin)."""
    loader = importlib.machinery.SourceFileLoader("dfPlot", DFPLOT)
    spec = importlib.util.spec_from_loader("dfPlot", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    assert module.loadLibraries() is None
    return module


def pngSize(path):
    """(width, height) from the IHDR chunk; fails unless the file starts like a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert head[12:16] == b"IHDR", f"{path} has no IHDR chunk first"
    return struct.unpack(">II", head[16:24])


class DfPlotTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="dfdrl_dfPlot_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def run_dfPlot(self, *args):
        return subprocess.run([DFPLOT, *args], capture_output=True, text=True, timeout=120)

    def assertPlots(self, result, png, size=None):
        """dfPlot succeeded and wrote a PNG of `size` (or at least 600 × 300) that is not blank."""
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertTrue(os.path.isfile(png), f"no {png}\n{result.stdout}{result.stderr}")
        width, height = pngSize(png)
        if size:
            self.assertEqual((width, height), size)
        else:
            self.assertGreaterEqual(width, 600)
            self.assertGreaterEqual(height, 300)
        import matplotlib.image  # here: the tests of bad input do without its import time

        pixels = (matplotlib.image.imread(png)[::2, ::2, :3] * 255).astype(np.uint32)
        self.assertGreater(pixels.std(), 10, f"{png} looks blank")
        colours = np.unique(pixels[..., 0] << 16 | pixels[..., 1] << 8 | pixels[..., 2])
        self.assertGreater(colours.size, 50, f"{png} has hardly any colours")

    def assertFails(self, result, *fragments):
        """dfPlot failed with status 1 and a one-line message holding every fragment, no traceback."""
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        for f in fragments:
            self.assertIn(f, result.stderr)

    def plots(self, plot, case, *options, size=None):
        """dfPlot PLOT -case CASE OPTIONS… writes a good PNG."""
        png = os.path.join(self.dir, f"{plot}.png")
        if os.path.exists(png):
            os.remove(png)
        self.assertPlots(self.run_dfPlot(plot, "-case", case, *options, "-output", png), png, size)

    # ---- each plot on its own files ----------------------------------------------------------------

    def test_learningCurvesOfOneTraining(self):
        self.plots("learning", fixtures.trainingCase(self.dir), size=(1200, 1350))

    def test_learningCurvesOfSweepGroupsWithBands(self):
        self.plots("learning", fixtures.sweepCase(self.dir), "-band", "std", "-average", "5", size=(1200, 1350))
        # The DF entries have diagnostics: their figure beside the learning curves, seeds as one band.
        self.assertPlots(subprocess.CompletedProcess([], 0, "", ""), os.path.join(self.dir, "learningDiagnostics.png"),
                         (1800, 1350))

    def test_learningDrawsTheEvaluationsAndTheDiagnostics(self):
        case = fixtures.trainingCase(self.dir)
        r = self.run_dfPlot("learning", "-case", case)
        self.assertPlots(r, os.path.join(case, "plots", "learning.png"), (1200, 1350))
        self.assertPlots(r, os.path.join(case, "plots", "learningDiagnostics.png"), (1800, 1350))
        module = loadDfPlot()
        evaluation = module.readEvaluation(os.path.join(case, "training", "learningCurve.dat"))
        self.assertEqual(list(evaluation["episodes"]), [10, 20, 30, 40, 50, 60])
        d = module.readDiagnostics(os.path.join(case, "training", "learningCurve.dat"))
        self.assertEqual(d["episode"][0], 5)
        self.assertAlmostEqual(d["criticLoss2"][0] / d["criticLoss1"][0], 1.1, places=4)
        # Without the two files (a training from before them) the learning curves alone, as before.
        os.remove(os.path.join(case, "training", "evaluation.dat"))
        os.remove(os.path.join(case, "training", "diagnostics.dat"))
        os.remove(os.path.join(case, "plots", "learningDiagnostics.png"))
        r = self.run_dfPlot("learning", "-case", case)
        self.assertPlots(r, os.path.join(case, "plots", "learning.png"), (1200, 1350))
        self.assertFalse(os.path.exists(os.path.join(case, "plots", "learningDiagnostics.png")))

    def test_ppoDiagnosticsHaveTheirOwnPanels(self):
        case = fixtures.trainingCase(self.dir)
        fixtures.ppoDiagnostics(os.path.join(case, "training", "diagnostics.dat"), 60, 1)
        r = self.run_dfPlot("learning", "-case", case)
        self.assertPlots(r, os.path.join(case, "plots", "learningDiagnostics.png"), (1800, 1350))
        d = loadDfPlot().readDiagnostics(os.path.join(case, "training", "learningCurve.dat"))
        self.assertEqual(d["algorithm"], "PPO")
        self.assertEqual(list(d["episode"][:3]), [4, 8, 12])
        self.assertTrue(all(d["clipFraction"] < 0.1))

    def test_diagnosticsWithoutAColumnNamesFileAndHeaderLine(self):
        case = fixtures.trainingCase(self.dir)
        path = os.path.join(case, "training", "diagnostics.dat")
        fixtures.replaceLine(path, 2, "# episode\tenvironment\tenvSteps\tupdates\tcriticLoss1\tcriticLoss2\t"
                             "actorLoss\tmeanQ\talpha\tentropy\tcriticGradNorm1\tcriticGradNorm2\tactorGradNormX")
        self.assertFails(self.run_dfPlot("learning", "-case", case), f"{path}:2:", "actorGradNorm")

    def test_learningCurvesWithLabels(self):
        case = fixtures.sweepCase(self.dir)
        df = [os.path.join(case, "sweep", e) for e in sorted(os.listdir(os.path.join(case, "sweep"))) if "-DF-" in e]
        self.plots("learning", case, *sum((["-curve", f"DF-SAC={e}"] for e in df), []),
                   "-curve", os.path.join(df[0], "training", "learningCurve.dat"), size=(1200, 1350))

    def test_forcesWithAndWithoutControl(self):
        self.plots("forces", fixtures.trainingCase(self.dir), size=(1500, 1275))

    def test_forcesDrawTheJetsAndTheRotatingWallsInPanelsOfTheirOwn(self):
        case = fixtures.trainingCase(self.dir)
        for path in (os.path.join(case, "postProcessing/forceCoeffs/0/coefficient.dat"),
                     os.path.join(case, "evaluation/postProcessing/forceCoeffs/2/coefficient.dat")):
            fixtures.replaceLine(path, 10, "# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v\tQstar_jet1\tomega_cylinder")
        history = loadDfPlot().ForceHistory([os.path.join(case, "postProcessing/forceCoeffs/0/coefficient.dat")])
        self.assertEqual(history.controlNames("Qstar_"), ["Qstar_jet1"])
        self.assertEqual(history.controlNames("omega_"), ["omega_cylinder"])
        self.plots("forces", case, size=(1500, 1275))

    def test_forcesOfExplicitFilesAndWindow(self):
        case = fixtures.trainingCase(self.dir)
        self.plots("forces", case, "-from", "2.1", "-to", "2.4",
                   "-controlled", os.path.join(case, "evaluation/postProcessing/forceCoeffs/2/coefficient.dat"),
                   "-uncontrolled", os.path.join(case, "postProcessing/forceCoeffs/0/coefficient.dat"),
                   size=(1500, 1275))

    def test_psdFromTheFilesAndEstimatedHere(self):
        case = fixtures.trainingCase(self.dir)
        self.plots("psd", case, size=(1650, 690))
        self.plots("psd", case, "-segment", "0.25", size=(1650, 690))

    def test_sweepAgainstThetaAndN(self):
        png = os.path.join(self.dir, "sweep.png")
        r = self.run_dfPlot("sweep", "-case", fixtures.sweepCase(self.dir), "-title", "A study", "-output", png)
        self.assertPlots(r, png, (1650, 1950))
        # the 147 wake probes have no θ or N: they are the reference lines, one per state
        self.assertIn("L_I (DF, vanilla) drawn as horizontal lines", r.stdout)

    def test_sweepMetricsOfTodaysAndOlderSummaries(self):
        """dfEval's std C_L and the jets' change between actions where the summary has them; an older
        summary's training std C_L instead, and no actuation (NaN, a panel that says so)."""
        dfPlot = loadDfPlot()
        today = dfPlot.Table(os.path.join(fixtures.sweepCase(self.dir), "sweep", "summary.dat"), text=True)
        values, source = dfPlot.sweepMetric(today, "evaluationStdCl", "stdCl", "dfEval")
        self.assertEqual(source, "dfEval")
        self.assertTrue(np.allclose(values, today.column("evaluationStdCl")))
        change, _ = dfPlot.sweepMetric(today, "actuationChange", None, "dfEval")
        self.assertTrue(np.isnan(change[0]) and np.isfinite(change[1]))  # L_III seed 0 was evaluated before
        older = dfPlot.Table(os.path.join(fixtures.sweepCase(self.dir, collected=True), "sweep", "summary.dat"),
                             text=True)
        values, source = dfPlot.sweepMetric(older, "evaluationStdCl", "stdCl", "dfEval")
        self.assertEqual(source, "last 10 training episodes")
        self.assertTrue(np.allclose(values, older.column("stdCl")))
        change, source = dfPlot.sweepMetric(older, "actuationChange", None, "dfEval")
        self.assertIsNone(source)
        self.assertTrue(np.isnan(change).all())

    def test_collectedSweepFromResultsFolders(self):
        # entries run elsewhere and copied back: only their results/ folders, no training/ or constant/
        case = fixtures.sweepCase(self.dir, collected=True)
        self.plots("sweep", case, size=(1650, 1950))
        self.plots("learning", case, size=(1200, 1350))

    def test_vorticityOnAMeshWithAnObstacle(self):
        case = fixtures.boxCase(self.dir)
        self.plots("vorticity", case, "-range", "30")
        self.plots("vorticity", case, "-window", "0.2,0.8", "-time", "1")

    def test_meanVorticityFromUMean(self):
        """-mean draws ω of the UMean that fieldAverage writes, and names the file when it is missing."""
        case = fixtures.boxCase(self.dir)
        self.assertFails(self.run_dfPlot("vorticity", "-case", case, "-mean"), os.path.join(case, "<time>", "UMean"))
        with open(os.path.join(case, "1", "UMean"), "w") as f:
            f.write(fixtures.read(os.path.join(case, "1", "U")).replace("object      U;", "object      UMean;"))
        self.plots("vorticity", case, "-mean")

    def policyResults(self, case, entries):
        """CASE/results/<entry>/ with result.dat and dfEval's forceSummary.dat: (name, state, drag
        reduction, std C_L, mean |Q*|, mean |ΔQ*|), the jets' None for an entry evaluated before them."""
        for name, state, drag, stdCl, q, dq in entries:
            folder = os.path.join(self.dir, case, "results", name)
            fixtures.write(os.path.join(folder, "result.dat"), f"name: {name}\nstate: {state}\nseed: 1\n")
            jets = f"meanAbsQstar_jet1\t{q}\nmeanAbsChangeQstar_jet1\t{dq}\n" if q is not None else ""
            fixtures.write(os.path.join(folder, "forceSummary.dat"), "# Force summary\n#\n# key\tvalue\n"
                           f"meanCd\t2.95\nstdCl\t{stdCl}\ndragReduction\t{drag}\n{jets}")
        return os.path.join(self.dir, case, "results")

    def test_policiesOfSeveralCasesSideBySide(self):
        a = self.policyResults("fixedAlpha", [("L_II-DF-seed1", "dynamicFeature", 7.05, 0.40, 0.012, 0.010),
                                              ("L_II-vanilla-seed1", "vanilla", 6.15, 0.33, 0.008, 0.003),
                                              ("L_III-theta150-DF-seed1", "dynamicFeature", 7.6, 0.31, 0.011, 0.007)])
        b = self.policyResults("automaticAlpha", [("L_II-DF-seed1", "dynamicFeature", 8.9, 1.44, None, None)])
        png = os.path.join(self.dir, "policies.png")
        r = self.run_dfPlot("policies", "-results", f"fixed={a}/L_II-*", "-results", b, "-uncontrolledStdCl", "0.72",
                            "-output", png)
        self.assertPlots(r, png, (1800, 750))
        dfPlot = loadDfPlot()
        label, entries = dfPlot.policyFolders(f"fixed={a}/L_II-*")  # the pattern picks the L_II entries
        self.assertEqual((label, [os.path.basename(e) for e in entries]),
                         ("fixed", ["L_II-DF-seed1", "L_II-vanilla-seed1"]))
        self.assertEqual(dfPlot.policyFolders(b)[0], "automaticAlpha")  # a results/ folder: its case's name
        p = dfPlot.readPolicy(entries[1])
        self.assertEqual((p["state"], p["dragReduction"], p["stdCl"], p["meanAbsQ"], p["meanAbsChange"]),
                         ("vanilla", 6.15, 0.33, 0.008, 0.003))
        self.assertTrue(np.isnan(dfPlot.readPolicy(os.path.join(b, "L_II-DF-seed1"))["meanAbsQ"]))
        # bad input: a folder without entries, an entry without its lift, no -results at all
        self.assertFails(self.run_dfPlot("policies", "-results", self.dir, "-output", png), self.dir,
                         "no results folder")
        summary = os.path.join(b, "L_II-DF-seed1", "forceSummary.dat")
        fixtures.write(summary, "# key\tvalue\ndragReduction\t8.9\n")
        self.assertFails(self.run_dfPlot("policies", "-results", b, "-output", png), summary, "no stdCl")
        r = self.run_dfPlot("policies", "-output", png)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("-results", r.stderr)

    def test_allPlotsOfATrainedCase(self):
        case = fixtures.trainingCase(self.dir)
        fixtures.boxMesh(case)
        r = self.run_dfPlot("all", "-case", case)
        for name in ("learning", "forces", "psd", "vorticity"):
            self.assertPlots(r, os.path.join(case, "plots", name + ".png"))
        self.assertIn("sweep: skipped", r.stdout)

    # ---- the numerics ------------------------------------------------------------------------------

    def test_vorticityRangeFollowsTheForceHistorysReferences(self):
        dfPlot = loadDfPlot()
        case = fixtures.trainingCase(self.dir)  # magUInf 1, lRef 0.1: the paper's cylinder
        self.assertAlmostEqual(dfPlot.defaultVorticityRange(case), 50.0)
        history = os.path.join(case, "postProcessing", "forceCoeffs", "0", "coefficient.dat")
        fixtures.replaceLine(history, 6, "# lRef    : 1")
        self.assertAlmostEqual(dfPlot.defaultVorticityRange(case), 5.0)
        self.assertAlmostEqual(dfPlot.defaultVorticityRange(os.path.join(self.dir, "nowhere")), 50.0)

    def test_vorticityOfARigidRotationIsTwiceItsRate(self):
        """Green–Gauss with linear face interpolation is exact for a linear velocity on a stretched
        Cartesian mesh, boundaries included when the patches carry their values."""
        dfPlot = loadDfPlot()
        case = fixtures.boxCase(self.dir, omega=1.7)
        mesh = dfPlot.Mesh2D(case)
        U, boundary = dfPlot.readVelocity(os.path.join(case, "1", "U"), mesh)
        w = dfPlot.vorticity(mesh, U, boundary)
        self.assertEqual(w.size, mesh.nCells)
        np.testing.assert_allclose(w, 2 * 1.7, rtol=0, atol=1e-9)
        np.testing.assert_allclose(mesh.V.sum(), fixtures.boxVolume(), rtol=1e-12)

    def test_welchMatchesTheProjectsScaling(self):
        """A sine of amplitude A: the density integrates to A²/2 (Parseval), peaking at its frequency."""
        dfPlot = loadDfPlot()
        dt, A, f0 = 1e-3, 0.7, 5.0
        t = np.arange(4000) * dt
        f, P = dfPlot.welch(A * np.sin(2 * np.pi * f0 * t), dt, 1000, 0.5)
        self.assertAlmostEqual(np.sum(P) * (f[1] - f[0]), A * A / 2, delta=1e-3)
        self.assertAlmostEqual(dfPlot.peakSt(f, P), f0, delta=0.02)

    def history(self, dfPlot, amplitude, end=5.0):
        """A force history to t = end: C_L = amplitude(t) sin(2π 3 t), sampled every 1e-3."""
        t = np.arange(0.0, end + 1e-9, 1e-3)
        path = os.path.join(self.dir, "history", "0", "coefficient.dat")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write("# Time\tCd\tCl\n")
            for ti in t:
                f.write(f"{ti:.6f}\t3.2\t{amplitude(ti) * np.sin(2 * np.pi * 3 * ti):.8f}\n")
        return dfPlot.ForceHistory([path])

    def test_uncontrolledIsContinuedOnlyFromAPeriodicStretch(self):
        """The quick tutorial's case: the stored run ends at t = 5 still in its start-up (a growing
        lift), so the window [5, 6.5] gets no "continued" curve; a settled run is continued."""
        dfPlot = loadDfPlot()
        growing = self.history(dfPlot, lambda t: 0.1 * t)
        part, shift, how = dfPlot.uncontrolledOverWindow(growing, 5.0, 6.5)
        self.assertEqual(part.t.size, 0)
        self.assertIn("start-up", how)
        settled = self.history(dfPlot, lambda t: min(1.0, t))
        part, shift, how = dfPlot.uncontrolledOverWindow(settled, 5.0, 6.5)
        self.assertGreater(part.t.size, 1000)
        self.assertAlmostEqual(shift, 5 / 3, delta=0.01)  # 5 periods of 1/3
        np.testing.assert_allclose(part["Cl"], np.sin(2 * np.pi * 3 * part.t), atol=0.01)

    def test_liftAxisClipsTheStartUpSpikeOnly(self):
        dfPlot = loadDfPlot()
        cl = np.sin(np.linspace(0, 40 * np.pi, 4000))
        low, high, clipped = dfPlot.robustLimits(cl)
        self.assertFalse(clipped)
        self.assertLessEqual(low, -1.0)
        self.assertGreaterEqual(high, 1.0)
        low, high, clipped = dfPlot.robustLimits(np.concatenate([[25.0], cl]))
        self.assertTrue(clipped)
        self.assertLess(high, 1.5)
        self.assertGreater(low, -1.5)

    def test_uncontrolledWindowKeepsItsFirstSampleWhenTheEndMinusTheDurationRoundsUp(self):
        """The controlled spectrum's window of 47 samples, 0.046 long, taken from a history ending at 12.3:
        12.3 - 0.046 is 12.254000000000001 in floating point, above the sample at 12.254, which must stay."""
        dfPlot = loadDfPlot()
        history = self.history(dfPlot, lambda t: 1.0, end=12.3)
        spectrum = dfPlot.welchOfHistory(history, 0.046, 0.047, 0.5, "uncontrolled")
        self.assertIn("[12.25, 12.3]", spectrum.label)

    def test_psdPeakInTheLowestBinsIsNotResolved(self):
        dfPlot = loadDfPlot()
        St = np.arange(50) * 0.02
        self.assertFalse(dfPlot.peakResolved(St, 0.059))  # about 3 bins: the window's length
        self.assertTrue(dfPlot.peakResolved(St, 0.3))

    def test_oldLearningCurvesAreRenumberedFromOne(self):
        dfPlot = loadDfPlot()
        header = "# episode\tenvironment\tenvSteps\treturn\tCd\tCl\tstdCl\tmeanAbsCl\tdragReduction\twallTime\n"
        rows = "0\t0\t4\t-1\t3.2\t0\t0.5\t0.4\t1\t1\n1\t1\t4\t-1\t3.1\t0\t0.5\t0.4\t2\t1\n"
        old = os.path.join(self.dir, "old.dat")
        new = os.path.join(self.dir, "new.dat")
        with open(old, "w") as f:
            f.write(header + rows)
        with open(new, "w") as f:
            f.write("# episodes : counted from 1\n" + header + rows.replace("0\t0\t4", "1\t0\t4", 1)
                    .replace("1\t1\t4", "2\t1\t4", 1))
        np.testing.assert_array_equal(dfPlot.readLearningCurve(old)["episode"], [1, 2])
        np.testing.assert_array_equal(dfPlot.readLearningCurve(new)["episode"], [1, 2])

    # ---- bad input ---------------------------------------------------------------------------------

    def test_malformedRowNamesFileAndLine(self):
        case = fixtures.trainingCase(self.dir)
        curve = os.path.join(case, "training", "learningCurve.dat")
        fixtures.replaceLine(curve, 6, "3\t1\t400\t-14.1\tnan?\t0.0\t1.4\t1.1\t-1.0\t79.5")
        self.assertFails(self.run_dfPlot("learning", "-case", case), f"{curve}:6:", "'nan?'", "Cd")

    def test_shortRowNamesFileAndLine(self):
        case = fixtures.sweepCase(self.dir)
        summary = os.path.join(case, "sweep", "summary.dat")
        fixtures.replaceLine(summary, 4, "L_III-theta0-DF-seed0\tL_III\ttheta 0\tdynamicFeature\t0\t3.0")
        self.assertFails(self.run_dfPlot("sweep", "-case", case), f"{summary}:4:", "6 values")

    def test_missingColumnNamesFileAndHeaderLine(self):
        case = fixtures.trainingCase(self.dir)
        history = os.path.join(case, "postProcessing", "forceCoeffs", "0", "coefficient.dat")
        fixtures.replaceLine(history, 10, "# Time\tCd\tLift\tCd_p\tCd_v\tCl_p\tCl_v\tQstar_jet1\tQstar_jet2")
        self.assertFails(self.run_dfPlot("forces", "-case", case), f"{history}:10:", "no column 'Cl'")

    def test_missingFileIsNamed(self):
        missing = os.path.join(self.dir, "nowhere", "psd.dat")
        self.assertFails(self.run_dfPlot("psd", "-case", self.dir, "-controlled", missing), missing)
        self.assertFails(self.run_dfPlot("sweep", "-case", self.dir), os.path.join(self.dir, "sweep", "summary.dat"))
        self.assertFails(self.run_dfPlot("learning", "-case", self.dir), "learningCurve.dat")

    def test_brokenMeshIsNamed(self):
        case = fixtures.boxCase(self.dir)
        faces = os.path.join(case, "constant", "polyMesh", "faces")
        text = fixtures.read(faces)
        with open(faces, "w") as f:
            f.write(text[:len(text) // 2])  # cut in the middle of the list
        self.assertFails(self.run_dfPlot("vorticity", "-case", case), faces)
        U = os.path.join(case, "2", "U")  # the latest time
        with open(faces, "w") as f:
            f.write(text)
        with open(U, "w") as f:
            f.write(fixtures.read(U).replace("internalField", "internalFeld"))
        self.assertFails(self.run_dfPlot("vorticity", "-case", case), U, "internalField")

    def test_badCommandLineIsStatus2(self):
        for args in (["nosuchplot"], ["learning", "-nosuchoption"], ["forces", "-from"],
                     ["forces", "-from", "soon"]):
            r = self.run_dfPlot(*args)
            self.assertEqual(r.returncode, 2, f"{args}: {r.stdout}{r.stderr}")
            self.assertNotIn("Traceback", r.stderr)
        r = self.run_dfPlot("-help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("vorticity", r.stdout)


if __name__ == "__main__":
    unittest.main()
