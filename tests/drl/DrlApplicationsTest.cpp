// dfTrain and dfEval end to end on the developed coarse flow with a small agent: outputs,
// resuming a killed training, and the errors for bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../control/PlantCase.hpp"

using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

const char* smallAgent = R"(state:
  type: dynamicFeature
  history: 4
sac:
  actorHidden: [16, 16]
  criticHidden: [16, 16]
  batchSize: 16
  warmupSteps: 10
training:
  episodes: EPISODES
  environments: 2
  checkpointInterval: 2
  evaluationInterval: 2
  seed: 3
)";

fs::path trainingCase(const std::string& name, int episodes) {
    const fs::path dir = copyOfDevelopedCase(name);
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 4");
    std::ofstream(dir / "constant/agentProperties")
        << std::regex_replace(smallAgent, std::regex("EPISODES"), std::to_string(episodes));
    return dir;
}

RunResult app(const std::string& name, const fs::path& dir, const std::string& options = "") {
    return run((binDir / name).string() + " -case " + dir.string() + " " + options);
}

/// The rows of training/<file> without their wall-time column (which differs from run to run).
std::vector<std::string> curveRows(const fs::path& dir, const std::string& file = "learningCurve.dat") {
    std::istringstream in(readFile(dir / "training" / file));
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#')
            rows.push_back(line.substr(0, line.rfind('\t')));
    return rows;
}

} // namespace

TEST(DrlApplications, TrainWritesItsOutputsAndEvalRunsThePolicy) {
    // 3 episodes on 2 environments: two whole rounds, 4 episodes, and the log says so.
    const fs::path dir = trainingCase("train", 3);
    const RunResult train = app("dfTrain", dir);
    ASSERT_EQ(train.status, 0) << train.output;
    EXPECT_NE(train.output.find("4 episodes (episodes: 3 rounded up to whole rounds of the environments)"),
              std::string::npos)
        << train.output;
    EXPECT_NE(train.output.find("episode    4/4"), std::string::npos) << train.output;
    EXPECT_NE(train.output.find("ETA"), std::string::npos);
    ASSERT_EQ(curveRows(dir).size(), 4u);
    EXPECT_EQ(curveRows(dir).front().substr(0, 2), "1\t"); // episodes count from 1, as in the log
    // Deterministic evaluations after episodes 2 and 4, and the SAC diagnostics of the episodes that learnt.
    const std::vector<std::string> evaluations = curveRows(dir, "evaluation.dat");
    ASSERT_EQ(evaluations.size(), 2u);
    EXPECT_EQ(evaluations[1].substr(0, 2), "4\t");
    EXPECT_NE(train.output.find("evaluation after 4 episodes"), std::string::npos) << train.output;
    const std::string diagnostics = readFile(dir / "training/diagnostics.dat");
    EXPECT_NE(
        diagnostics.find("# episode\tenvironment\tenvSteps\tupdates\tcriticLoss1\tcriticLoss2\tactorLoss\t"
                         "meanQ\talpha\tentropy\tcriticGradNorm1\tcriticGradNorm2\tactorGradNorm\n"),
        std::string::npos)
        << diagnostics;
    EXPECT_GE(curveRows(dir, "diagnostics.dat").size(), 1u) << diagnostics;
    EXPECT_TRUE(fs::exists(dir / "training/checkpoint"));
    EXPECT_TRUE(fs::exists(dir / "training/policy"));
    // policy.best is the policy of the evaluation with the higher return: the last one (written with the
    // final checkpoint's policy) if episode 4's is higher, else episode 2's, which the final policy is not.
    const double return2 = std::stod(evaluations[0].substr(evaluations[0].find('\t', 2) + 1));
    const double return4 = std::stod(evaluations[1].substr(evaluations[1].find('\t', 2) + 1));
    ASSERT_TRUE(fs::exists(dir / "training/policy.best"));
    EXPECT_EQ(readFile(dir / "training/policy.best") == readFile(dir / "training/policy"), return4 > return2)
        << return2 << " " << return4;
    EXPECT_NE(train.output.find("(best so far: policy.best)"), std::string::npos) << train.output;
    // The training wrote nothing into the case's own outputs.
    EXPECT_FALSE(fs::exists(dir / "postProcessing/forceCoeffs/4"));

    const RunResult eval = app("dfEval", dir, "-actions 6");
    ASSERT_EQ(eval.status, 0) << eval.output;
    EXPECT_NE(eval.output.find("drag reduction"), std::string::npos) << eval.output;
    const fs::path out = dir / "evaluation";
    EXPECT_TRUE(fs::exists(out / "4.15/U")); // 6 actions of 0.025 from t = 4
    const std::string summary = readFile(out / "postProcessing/forceCoeffs/summary.dat");
    EXPECT_NE(summary.find("dragReduction"), std::string::npos) << summary;
    // What the jet did at the ends of the actions in the window [4.075, 4.15].
    EXPECT_NE(summary.find("actions\t4\n"), std::string::npos) << summary;
    EXPECT_NE(summary.find("meanAbsChangeQstar_jet1\t"), std::string::npos) << summary;
    EXPECT_NE(eval.output.find("Qstar_jet1 at the ends of 4 actions"), std::string::npos) << eval.output;
    EXPECT_TRUE(fs::exists(out / "postProcessing/forceCoeffs/spectrum/psd.dat"));
    const std::string forces = readFile(out / "postProcessing/forceCoeffs/4/coefficient.dat");
    EXPECT_NE(forces.find("Qstar_jet1"), std::string::npos);
    // Time averages of the uncontrolled run stay behind; with fieldAverage in controlDict the
    // evaluation's means cover the controlled run alone.
    std::ofstream(dir / "system/controlDict", std::ios::app)
        << "  fieldAverage1:\n    type: fieldAverage\n    fields: [U]\n";
    fs::copy_file(dir / "4/U", dir / "4/UMean"); // as an uncontrolled run with fieldAverage leaves it
    fs::create_directories(dir / "4/uniform/functionObjects");
    std::ofstream(dir / "4/uniform/functionObjects/fieldAverage1") << "totalTime:\n  U: 4\n";
    const RunResult averaged = app("dfEval", dir, "-actions 2");
    ASSERT_EQ(averaged.status, 0) << averaged.output;
    EXPECT_FALSE(fs::exists(out / "4/UMean"));
    EXPECT_FALSE(fs::exists(out / "4/uniform/functionObjects"));
    const std::string state = readFile(out / "4.05/uniform/functionObjects/fieldAverage1");
    const std::size_t at = state.find("U: ");
    ASSERT_NE(at, std::string::npos) << state;
    EXPECT_NEAR(std::stod(state.substr(at + 3)), 0.05, 1e-12) << state; // two actions of 0.025
    // Its own folder (it carries dfEval's marker) is replaced by the next evaluation.
    const RunResult again = app("dfEval", dir, "-actions 2");
    ASSERT_EQ(again.status, 0) << again.output;
    EXPECT_FALSE(fs::exists(out / "4.15"));
    EXPECT_TRUE(fs::exists(out / "4.05/U"));

    // The flow solver runs the same case (controller `policy`) by loading the RL library, which it does
    // not link, and gives dfEval's forces to the last digit.
    const fs::path solverRun = dir / "solverRun";
    fs::create_directories(solverRun);
    for (const char* part : {"system", "constant", "4"})
        fs::copy(out / part, solverRun / part, fs::copy_options::recursive);
    const RunResult solver = app("cylinderFoamDRL", solverRun);
    ASSERT_EQ(solver.status, 0) << solver.output;
    EXPECT_NE(solver.output.find("controller  : policy"), std::string::npos) << solver.output;
    EXPECT_EQ(readFile(solverRun / "postProcessing/forceCoeffs/4/coefficient.dat"),
              readFile(out / "postProcessing/forceCoeffs/4/coefficient.dat"));
}

TEST(DrlApplications, KilledTrainingResumesAsIfUninterrupted) {
    const fs::path straight = trainingCase("straight", 8);
    ASSERT_EQ(app("dfTrain", straight).status, 0);

    const fs::path killed = trainingCase("killed", 8);
    const std::string command =
        (binDir / "dfTrain").string() + " -case " + killed.string() + " > /dev/null 2>&1 & echo $!";
    const std::string pid = run(command).output;
    // Kill it hard once a checkpoint is on disk (or it finished: then the resume has nothing to do).
    for (int i = 0; i < 600 && !fs::exists(killed / "training/checkpoint"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    run("kill -9 " + pid);
    run("sleep 0.2");
    ASSERT_TRUE(fs::exists(killed / "training/checkpoint"));
    const RunResult resumed = app("dfTrain", killed, "-resume");
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_EQ(curveRows(killed), curveRows(straight));
    EXPECT_EQ(curveRows(killed, "evaluation.dat"), curveRows(straight, "evaluation.dat"));
    EXPECT_EQ(curveRows(killed, "evaluation.dat").size(), 4u); // after episodes 2, 4, 6 and 8
    EXPECT_EQ(readFile(killed / "training/diagnostics.dat"), readFile(straight / "training/diagnostics.dat"));
    EXPECT_EQ(readFile(killed / "training/policy.best"), readFile(straight / "training/policy.best"));
}

TEST(DrlApplications, BadInputIsAClearError) {
    const fs::path dir = trainingCase("bad", 2);
    substituteInFile(dir / "constant/agentProperties", "batchSize", "batchSise");
    RunResult r = app("dfTrain", dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("agentProperties:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("batchSize"), std::string::npos) << r.output; // did you mean
    substituteInFile(dir / "constant/agentProperties", "batchSise", "batchSize");

    r = app("dfTrain", dir, "-resume");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("no checkpoint"), std::string::npos) << r.output;

    ASSERT_EQ(app("dfTrain", dir).status, 0);
    // A fresh start over a finished training would replace it: refused, the training kept.
    const std::string checkpoint = readFile(dir / "training/checkpoint");
    r = app("dfTrain", dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("holds a training: dfTrain -resume continues it"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(dir / "training/checkpoint"), checkpoint);
    // A truncated checkpoint.
    const std::string bytes = readFile(dir / "training/checkpoint");
    std::ofstream(dir / "training/checkpoint", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    r = app("dfTrain", dir, "-resume");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("training/checkpoint"), std::string::npos) << r.output;

    // A policy trained on one sensor evaluated with four.
    std::ofstream(dir / "constant/sensorProperties") << "layout: L_II\nN: 4\n";
    r = app("dfEval", dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("policy"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("4"), std::string::npos) << r.output;
}

// The episodes' developed flow must be this plant's: a training of a case whose ν or inlet was edited after
// its uncontrolled run is refused (naming the case's file, line and key, and the state's value); a state
// without the record (written before it existed) is used with a warning.
TEST(DrlApplications, AStateOfAnotherPlantIsRefused) {
    const fs::path dir = trainingCase("otherPlant", 2);
    const fs::path record = dir / "4/uniform/flowProperties";
    ASSERT_TRUE(fs::exists(record));
    EXPECT_NE(readFile(record).find("nu: 0.001"), std::string::npos) << readFile(record);
    ASSERT_EQ(app("dfTrain", dir).status, 0); // a policy for dfEval below
    fs::rename(dir / "training", dir / "trained");

    substituteInFile(dir / "constant/transportProperties", "nu: 1.0e-3", "nu: 2.0e-4");
    RunResult r = app("dfTrain", dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("constant/transportProperties:2:nu: 0.0002, but the state this run starts from"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("was computed with nu 0.001"), std::string::npos) << r.output;
    r = app("dfEval", dir, "-policy " + (dir / "trained/policy").string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("transportProperties:2:nu: 0.0002, but the state this run starts from"),
              std::string::npos)
        << r.output;
    substituteInFile(dir / "constant/transportProperties", "nu: 2.0e-4", "nu: 1.0e-3");

    substituteInFile(dir / "0/U", "Um              1.5;", "Um              1.2;");
    for (const char* application : {"dfTrain", "dfEval"}) {
        r = app(application, dir,
                std::string(application) == "dfEval" ? "-policy " + (dir / "trained/policy").string() : "");
        EXPECT_NE(r.status, 0) << application;
        EXPECT_NE(
            r.output.find("0/U:22:boundaryField.inlet.Um: '1.2', but the state this run starts from was "
                          "computed with '1.5'"),
            std::string::npos)
            << application << ": " << r.output;
    }
    substituteInFile(dir / "0/U", "Um              1.2;", "Um              1.5;");

    fs::remove(record);
    r = app("dfTrain", dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("has no uniform/flowProperties"), std::string::npos) << r.output;
}

// -threads replaces sac.threads for one run: the training is the same to the bit (the agent's products are),
// so a resumed run may take another number; a bad value is refused before anything is trained.
TEST(DrlApplications, ThreadsOptionReplacesTheDictionarysForOneRun) {
    const fs::path dir = trainingCase("threadsOption", 2);
    RunResult r = app("dfTrain", dir, "-threads 0");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("option -threads: expected auto or a whole number from 1 to 1024, found '0'"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "training/checkpoint"));
    r = app("dfTrain", dir, "-threads 3");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("3 thread(s) per update"), std::string::npos) << r.output;
    const fs::path alone = trainingCase("threadsOptionAlone", 2);
    substituteInFile(alone / "constant/agentProperties", "sac:\n", "sac:\n  threads: 1\n");
    r = app("dfTrain", alone);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 thread(s) per update"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(dir / "training/checkpoint"), readFile(alone / "training/checkpoint"));
}

TEST(DrlApplications, ResumeWithOtherEnvironmentsSensorsOrActuatorsIsRefused) {
    const fs::path dir = trainingCase("changedSetup", 2);
    ASSERT_EQ(app("dfTrain", dir).status, 0);
    substituteInFile(dir / "constant/agentProperties", "environments: 2", "environments: 1");
    RunResult r = app("dfTrain", dir, "-resume");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("agentProperties changed training.environments since the checkpoint"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("it was 'environments 2', it is 'environments 1'"), std::string::npos)
        << r.output;

    substituteInFile(dir / "constant/agentProperties", "environments: 1", "environments: 2");
    substituteInFile(dir / "constant/sensorProperties", "theta: 150", "theta: 151");
    r = app("dfTrain", dir, "-resume");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("sensorProperties changed the sensors since the checkpoint"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("theta 150"), std::string::npos) << r.output;

    // The same number of actions from other actuators would resume silently into another plant.
    substituteInFile(dir / "constant/sensorProperties", "theta: 151", "theta: 150");
    substituteInFile(dir / "constant/controlProperties", "smoothing: 0.1 ", "smoothing: 0.2 ");
    r = app("dfTrain", dir, "-resume");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("controlProperties changed the actuators since the checkpoint"),
              std::string::npos)
        << r.output;
    EXPECT_NE(
        r.output.find("it was 'actuator jet signal jet maxAmplitude 1.5 smoothing 0.1', it is 'actuator jet "
                      "signal jet maxAmplitude 1.5 smoothing 0.2'"),
        std::string::npos)
        << r.output;
}

// A checkpoint written before the record held the actuators resumes, saying what it cannot check.
TEST(DrlApplications, ResumeFromARecordWithoutActuatorsWarns) {
    const fs::path dir = trainingCase("oldSetupRecord", 2);
    ASSERT_EQ(app("dfTrain", dir).status, 0);
    const std::string record = readFile(dir / "training/checkpoint.setup");
    ASSERT_NE(record.find("actuator jet signal jet"), std::string::npos) << record;
    std::ofstream(dir / "training/checkpoint.setup") << record.substr(0, record.find("actuator "));
    substituteInFile(dir / "constant/agentProperties", "episodes: 2", "episodes: 4");
    const RunResult r = app("dfTrain", dir, "-resume");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("records no actuators"), std::string::npos) << r.output;
}

// PPO trains through the same dfTrain (with its own diagnostics), dfEval runs its policy, and its checkpoint
// does not resume as SAC's.
TEST(DrlApplications, PpoTrainsAndResumeWithAnotherAlgorithmIsRefused) {
    const fs::path dir = trainingCase("ppoThenSac", 2);
    const std::string sacAgent = std::regex_replace(smallAgent, std::regex("EPISODES"), "2");
    std::ofstream(dir / "constant/agentProperties")
        << std::regex_replace(sacAgent,
                              std::regex("sac:\n  actorHidden: \\[16, 16\\]\n  criticHidden: \\[16, 16\\]\n"
                                         "  batchSize: 16\n  warmupSteps: 10\n"),
                              "algorithm: PPO\nppo:\n  actorHidden: [16, 16]\n  valueHidden: [16, 16]\n"
                              "  rolloutSteps: 4\n  minibatches: 2\n");
    RunResult r = app("dfTrain", dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("agent       : PPO on the dynamicFeature state"), std::string::npos) << r.output;
    std::ifstream diagnostics(dir / "training/diagnostics.dat");
    const std::string text{std::istreambuf_iterator<char>(diagnostics), std::istreambuf_iterator<char>()};
    EXPECT_NE(text.find("PPO diagnostics"), std::string::npos) << text;
    EXPECT_NE(text.find("policyLoss\tvalueLoss"), std::string::npos) << text;
    const RunResult eval = app("dfEval", dir, "-actions 2");
    ASSERT_EQ(eval.status, 0) << eval.output;
    EXPECT_NE(eval.output.find("drag reduction"), std::string::npos) << eval.output;

    std::ofstream(dir / "constant/agentProperties") << sacAgent;
    r = app("dfTrain", dir, "-resume");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find((dir / "training/checkpoint").string() +
                            ": the checkpoint was written by a PPO agent, "
                            "but this training's algorithm is SAC"),
              std::string::npos)
        << r.output;
}
