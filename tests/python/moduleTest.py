"""Tests of the Python module dfdrl (python/, docs/python.md) on the quick tutorial's case.

ctest runs one method per test (tests/CMakeLists.txt), after `moduleTest.py prepare DIR` has made
the case once (mesh, uncontrolled flow to t = 5): DFDRL_CASE names it, DFDRL_BIN the applications,
PYTHONPATH the module.  The C++ side they are compared with is tests/python/reference/
EnvironmentReference.cpp (DFDRL_REFERENCE): the same episode driven as dfTrain drives it.
Without NumPy the file exits with 77 (skipped).
"""
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

if importlib.util.find_spec("numpy") is None:
    print(f"skipped: no numpy for {sys.executable} (etc/install-dependencies.sh)")
    sys.exit(77)
import numpy as np  # noqa: E402

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CASE = os.environ.get("DFDRL_CASE", "")
REFERENCE = os.environ.get("DFDRL_REFERENCE", "")


def prepare(target):
    """The quick tutorial, meshed and run uncontrolled to its stored state (t = 5)."""
    if os.path.exists(target):
        shutil.rmtree(target)
    shutil.copytree(os.path.join(SOURCE, "tutorials", "cylinder2D", "Re100-quick"), target)
    bin_dir = os.environ["DFDRL_BIN"]
    for app in ("cylinderMesh", "cylinderFoamDRL"):
        with open(os.path.join(target, f"log.{app}"), "w") as log:
            subprocess.run([os.path.join(bin_dir, app), "-case", target], stdout=log, stderr=subprocess.STDOUT,
                           check=True)


def reference(*args):
    """The C++ reference's output lines, each a NumPy array (exact: printed with 17 digits)."""
    out = subprocess.run([REFERENCE, *map(str, args)], capture_output=True, text=True, check=True).stdout
    return [np.array([float(x) for x in line.split()]) for line in out.splitlines()]


class ModuleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import dfdrl
        cls.dfdrl = dfdrl

    def test_spacesResetAndStep(self):
        env = self.dfdrl.FlowControlEnv(case=CASE)
        self.assertEqual(env.observation_space.shape, (1,))  # L_III: one surface sensor
        self.assertEqual(env.action_space.shape, (1,))
        self.assertEqual((env.action_space.low[0], env.action_space.high[0]), (-1.0, 1.0))
        obs, info = env.reset(seed=3)
        self.assertEqual(obs.shape, (1,))
        self.assertEqual(obs.dtype, np.float64)
        self.assertAlmostEqual(info["time"], 5.0)
        obs, reward, terminated, truncated, info = env.step(np.array([0.2]))
        self.assertIsInstance(reward, float)
        self.assertFalse(terminated)
        self.assertFalse(truncated)
        for key in ("Cd", "Cl", "amplitude", "time"):
            self.assertIn(key, info)
        self.assertAlmostEqual(info["time"], 5.025, places=9)  # one action of 50 steps of 5e-4

    def test_episodeIsTruncatedAfterItsActions(self):
        env = self.dfdrl.FlowControlEnv(case=CASE)
        env.reset()
        n = env.core.actions_per_episode
        flags = [env.step([0.0])[3] for _ in range(n)]
        self.assertEqual(flags, [False] * (n - 1) + [True])

    def test_sameEpisodeAsTheCppEnvironment(self):
        actions = [0.5, -1.5, 0.25, 0.0, 1.0, -0.3]  # -1.5: clipped to the box on both sides
        for state in ("sensors", "agent"):
            with self.subTest(state=state):
                expected = reference("episode", CASE, state, 7, *actions)
                env = self.dfdrl.FlowControlEnv(case=CASE, state=state)
                obs, _ = env.reset(seed=7)
                np.testing.assert_array_equal(obs, expected[0])
                for k, a in enumerate(actions):
                    obs, reward, _, truncated, _ = env.step([a])
                    self.assertEqual(reward, expected[1 + 2 * k][0])
                    self.assertEqual(truncated, bool(expected[1 + 2 * k][1]))
                    np.testing.assert_array_equal(obs, expected[2 + 2 * k])
                if state == "agent":  # the tutorial's dynamic feature: 30 rows of (sensor, action)
                    self.assertEqual(obs.shape, (60,))

    def test_vectorEnvironmentIsTheSingleOnesSideBySide(self):
        vec = self.dfdrl.VectorFlowControlEnv(case=CASE, num_envs=2)
        singles = [self.dfdrl.FlowControlEnv(case=CASE) for _ in range(2)]
        obs, _ = vec.reset(seed=11)
        self.assertEqual(obs.shape, (2, 1))
        for i, env in enumerate(singles):
            np.testing.assert_array_equal(env.reset(seed=11 + i)[0], obs[i])
        for actions in ([[0.4], [-0.6]], [[1.0], [0.1]]):
            obs, rewards, terminated, truncated, infos = vec.step(np.array(actions))
            self.assertEqual((rewards.shape, terminated.shape, len(infos)), ((2,), (2,), 2))
            self.assertFalse(obs.flags.owndata)  # the C++ array itself, handed over without a copy
            for i, env in enumerate(singles):
                o, r, _, _, info = env.step(actions[i])
                np.testing.assert_array_equal(o, obs[i])
                self.assertEqual(r, rewards[i])
                self.assertEqual(info["Cd"], infos[i]["Cd"])

    def test_controllerRunsAPolicyFileAsDfEval(self):
        with tempfile.TemporaryDirectory() as tmp:
            policy = os.path.join(tmp, "policy")
            expected = reference("policy", CASE, policy, 5, 6)
            controller = self.dfdrl.Controller(policy)
            self.assertEqual((controller.observation_size, controller.action_size, controller.state_size),
                             (1, 1, 60))
            env = self.dfdrl.FlowControlEnv(case=CASE)
            obs, _ = env.reset(seed=0)
            action = controller.reset(obs)
            for k in range(6):
                np.testing.assert_array_equal(action, expected[k])
                obs = env.step(action)[0]
                action = controller.act(obs)

    def test_exportedPolicyActsAsThePolicyFileInCppNumPyAndTorch(self):
        backends = ["numpy"] + (["torch"] if importlib.util.find_spec("torch") else [])
        with tempfile.TemporaryDirectory() as tmp:
            policy, exported = os.path.join(tmp, "policy"), os.path.join(tmp, "exported.json")
            expected = np.array(reference("policy", CASE, policy, 5, 8))
            self.dfdrl.export_policy(policy, exported)
            with np.load(os.path.join(tmp, "exported.npz")) as w:  # plain NumPy reads the weights
                self.assertEqual(sorted(w.files), ["W0", "W1", "W2", "b0", "b1", "b2"])
                self.assertEqual(w["W0"].shape, (128, 60))  # (out, in): the quick case's 128-wide actor
            # Read back by the C++ side (dfEval, the policy controller): the same actions, bit for bit.
            self.assertEqual(self.episodeActions(self.dfdrl.Controller(exported), len(expected)).tolist(),
                             expected.tolist())
            # Run by NumPy and PyTorch from the files alone: the same up to float32 round-off.
            for backend in backends:
                with self.subTest(backend=backend):
                    actions = self.episodeActions(self.dfdrl.ExportedPolicy(exported, backend=backend),
                                                  len(expected))
                    self.assertLess(np.abs(actions - expected).max(), 1e-6)

    def episodeActions(self, controller, n):
        env = self.dfdrl.FlowControlEnv(case=CASE)
        obs, _ = env.reset(seed=0)
        actions = [controller.reset(obs)]
        for _ in range(n - 1):
            actions.append(controller.act(env.step(actions[-1])[0]))
        return np.array(actions)

    def test_policyExportApplicationAndDfEvalOnTheExport(self):
        bin_dir = os.environ["DFDRL_BIN"]
        with tempfile.TemporaryDirectory() as tmp:
            policy, exported = os.path.join(tmp, "policy"), os.path.join(tmp, "p.json")
            reference("policy", CASE, policy, 5, 1)
            run = lambda *args: subprocess.run([os.path.join(bin_dir, args[0]), "-noBanner", *args[1:]],
                                               capture_output=True, text=True)
            r = run("policyExport", "-policy", policy, "-output", exported)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            r = run("dfEval", "-case", CASE, "-policy", exported, "-actions", "2", "-output",
                    os.path.join(tmp, "evaluation"))
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertTrue(os.path.exists(os.path.join(tmp, "evaluation", "postProcessing")))
            r = run("policyExport", "-policy", policy, "-output", os.path.join(tmp, "p.npz"))
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("must end in .json", r.stdout + r.stderr)
            # NumPy's compressed archives are refused by name (np.savez writes what is read).
            with np.load(os.path.join(tmp, "p.npz")) as w:
                np.savez_compressed(os.path.join(tmp, "p.npz"), **{k: w[k] for k in w.files})
            with self.assertRaisesRegex(OSError, r"p.npz member W0.npy: compressed .* np.savez"):
                self.dfdrl.Controller(exported)

    def test_torchExampleTrainsAFewActions(self):
        if importlib.util.find_spec("torch") is None:
            self.skipTest("no PyTorch (etc/install-dependencies.sh --torch)")
        script = os.path.join(SOURCE, "tutorials", "python", "trainSac.py")
        with tempfile.TemporaryDirectory() as tmp:
            # 2 flows × 140 actions: past the 200 random ones, so that the updates run too
            subprocess.run([sys.executable, script, CASE, "--episodes", "8", "--max-actions", "280",
                            "--output", tmp], check=True, capture_output=True, text=True)
            rows = np.loadtxt(os.path.join(tmp, "learningCurve.dat"), ndmin=2)
            self.assertEqual(rows.shape, (8, 3))
            self.assertTrue(np.all(np.isfinite(rows)))
            self.assertTrue(np.all((rows[:, 2] > 2.5) & (rows[:, 2] < 4.0)))  # mean C_D of a cylinder wake
            self.assertTrue(os.path.getsize(os.path.join(tmp, "actor.pt")) > 0)

    def test_tutorialAllrunTrainsFromACopy(self):
        if importlib.util.find_spec("torch") is None:
            self.skipTest("no PyTorch (etc/install-dependencies.sh --torch)")
        with tempfile.TemporaryDirectory() as tmp:
            tutorials = os.path.join(tmp, "tutorials")
            shutil.copytree(os.path.join(SOURCE, "tutorials", "python"), os.path.join(tutorials, "python"))
            shutil.copytree(os.path.join(SOURCE, "tutorials", "cylinder2D", "Re100-quick"),
                            os.path.join(tutorials, "cylinder2D", "Re100-quick"))
            environment = dict(os.environ, PATH=os.environ["DFDRL_BIN"] + os.pathsep + os.environ["PATH"])
            allrun = os.path.join(tutorials, "python", "Allrun")
            subprocess.run([allrun, "--episodes", "2", "--max-actions", "20"], check=True, env=environment,
                           capture_output=True, text=True)
            curve = os.path.join(tutorials, "python", "python-training", "learningCurve.dat")
            self.assertEqual(np.loadtxt(curve, ndmin=2).shape, (2, 3))
            subprocess.run([os.path.join(tutorials, "python", "Allclean")], check=True)
            self.assertEqual(sorted(os.listdir(os.path.join(tutorials, "python"))),
                             sorted(os.listdir(os.path.join(SOURCE, "tutorials", "python"))))

    def test_subclassesGymnasiumEnvWhenItCanBeImported(self):
        # Debian has no gymnasium: a stand-in package with what the module uses checks that branch.
        with tempfile.TemporaryDirectory() as tmp:
            gym = os.path.join(tmp, "gymnasium")
            os.makedirs(os.path.join(gym, "spaces"))
            with open(os.path.join(gym, "__init__.py"), "w") as f:
                f.write("class Env:\n    seeded = None\n"
                        "    def reset(self, *, seed=None, options=None):\n        Env.seeded = seed\n")
            with open(os.path.join(gym, "spaces", "__init__.py"), "w") as f:
                f.write("class Box:\n    def __init__(self, low, high, shape=None, dtype=None):\n"
                        "        self.low, self.high, self.shape = low, high, shape\n")
            code = ("import gymnasium, dfdrl, sys\n"
                    "env = dfdrl.FlowControlEnv(case=sys.argv[1])\n"
                    "assert isinstance(env, gymnasium.Env) and isinstance(env.action_space, gymnasium.spaces.Box)\n"
                    "env.reset(seed=13)\n"
                    "print(gymnasium.Env.seeded, env.action_space.shape)\n")
            environment = dict(os.environ, PYTHONPATH=tmp + os.pathsep + os.environ.get("PYTHONPATH", ""))
            r = subprocess.run([sys.executable, "-c", code, CASE], env=environment, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout, "13 (1,)\n")

    def test_twoActuatorsMakeATwoComponentActionSpace(self):
        # The jets and the cylinder wall turning (docs/control.md, "Two actuators"): one component each.
        with tempfile.TemporaryDirectory() as tmp:
            case = os.path.join(tmp, "case")
            shutil.copytree(CASE, case)
            for field in ("0/U", "5/U"):
                path = os.path.join(case, field)
                with open(path) as f:
                    text = f.read()
                with open(path, "w") as f:
                    f.write(re.sub(r"(cylinder\s*\{\s*)type\s+noSlip;", r"\1type rotatingWallVelocity; "
                                   r"origin (0.2 0.2 0); axis (0 0 1); omega 0; signal omega;", text))
            path = os.path.join(case, "constant", "controlProperties")
            with open(path) as f:
                text = f.read()
            with open(path, "w") as f:
                f.write(re.sub(r"actuation:\n(  .*\n){4}", "actuators:\n"
                               "  - {name: jets, signal: jet, maxAmplitude: 1.5}\n"
                               "  - {name: rotation, signal: omega, maxAmplitude: 20}\n"
                               "actionInterval: 0.025\n", text))
            env = self.dfdrl.FlowControlEnv(case=case)
            self.assertEqual(env.action_space.shape, (2,))
            np.testing.assert_array_equal(env.core.action_scale, [1.5, 20.0])
            env.reset()
            info = env.step(np.array([0.0, 0.5]))[4]
            self.assertEqual(info["amplitude_jets"], 0.0)
            self.assertAlmostEqual(info["amplitude_rotation"], 10.0 * (1.0 - 0.9 ** 50), places=12)
            self.assertEqual(info["omega_rotation"], info["amplitude_rotation"])
            with self.assertRaisesRegex(ValueError, r"1 × 2 .* not 1 × 1"):
                env.step([0.1])

    def test_badInputIsRefusedWithAClearMessage(self):
        env = self.dfdrl.FlowControlEnv(case=CASE)
        env.reset()
        with self.assertRaisesRegex(ValueError, r"1 × 1 .* not 1 × 2"):
            env.step([0.1, 0.2])
        with self.assertRaisesRegex(OSError, "no-such-case"):
            self.dfdrl.FlowControlEnv(case=os.path.join(CASE, "no-such-case"))
        with self.assertRaisesRegex(ValueError, "state must be one of"):
            self.dfdrl.FlowControlEnv(case=CASE, state="lifted")
        with tempfile.TemporaryDirectory() as tmp:
            broken = os.path.join(tmp, "case")
            shutil.copytree(CASE, broken)
            path = os.path.join(broken, "constant", "controlProperties")
            with open(path) as f:
                text = f.read()
            with open(path, "w") as f:
                f.write(text.replace("actionsPerEpisode:", "actionsPerEpisod:"))
            with self.assertRaisesRegex(ValueError, r"controlProperties:\d+.*actionsPerEpisod"):
                self.dfdrl.FlowControlEnv(case=broken)
        with self.assertRaisesRegex(OSError, "no-policy"):
            self.dfdrl.Controller(os.path.join(CASE, "no-policy"))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "prepare":
        prepare(sys.argv[2])
    else:
        result = unittest.main(exit=False).result
        if result.wasSuccessful() and result.testsRun and len(result.skipped) == result.testsRun:
            sys.exit(77)  # ctest: skipped
        sys.exit(0 if result.wasSuccessful() else 1)
