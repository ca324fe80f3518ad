#include "rl/PolicyExport.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"
#include "../Scratch.hpp"
#include "io/NpzArchive.hpp"

namespace dfdrl::rl {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    return test::scratchFile("rl/policyExport", name);
}

/// A policy for 3 sensors and 2 actions whose lifter has seen some readings.
Policy somePolicy(Standardisation standardisation) {
    StateLifterSettings s;
    s.history = 4;
    s.sensorScale = 0.7;
    s.actionScale = 1.3;
    s.standardisation = standardisation;
    StateLifter lifter(3, 2, s);
    Rng rng(3);
    lifter.reset(Eigen::Vector3d(0.1, -2.0, 5.0));
    for (int k = 0; k < 20; ++k)
        lifter.push(Eigen::Vector3d(rng.normal(), 3.0 * rng.normal(), 5.0 + 0.01 * rng.normal()),
                    Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1)));
    GaussianActor<Real> actor(lifter.stateSize(), 2, {8, 5}, rng);
    lifter.setFrozen(true);
    return {std::move(actor), std::move(lifter)};
}

/// The actions of two policies along one stream of readings, and whether they are identical.
void expectSameActions(Policy& a, Policy& b) {
    Rng rng(9);
    Eigen::Vector3d obs(0.3, 1.0, 5.02);
    Eigen::VectorXd sa = a.lifter.reset(obs), sb = b.lifter.reset(obs);
    for (int k = 0; k < 12; ++k) {
        ASSERT_EQ(sa, sb) << "state " << k;
        const auto actA = a.actor.deterministic(sa.cast<Real>());
        const auto actB = b.actor.deterministic(sb.cast<Real>());
        ASSERT_EQ(actA, actB) << "action " << k;
        obs = Eigen::Vector3d(rng.normal(), rng.normal(), 5.0 + 0.01 * rng.normal());
        sa = a.lifter.push(obs, actA.col(0).cast<double>());
        sb = b.lifter.push(obs, actB.col(0).cast<double>());
    }
}

TEST(PolicyExport, ReadsBackToAPolicyThatActsBitForBitTheSame) {
    for (const auto standardisation :
         {Standardisation::none, Standardisation::window, Standardisation::running}) {
        SCOPED_TRACE(standardisationName(standardisation));
        Policy original = somePolicy(standardisation);
        const fs::path json = scratch("policy-" + standardisationName(standardisation) + ".json");
        exportPolicy(original, json);
        EXPECT_TRUE(fs::exists(fs::path(json).replace_extension(".npz")));
        Policy back = readPolicy(json); // the .json name makes readPolicy import it
        EXPECT_EQ(back.actor.network().layerSizes(), original.actor.network().layerSizes());
        EXPECT_EQ(back.actor.network().parameters(), original.actor.network().parameters());
        EXPECT_TRUE(back.lifter.sameLayout(original.lifter));
        EXPECT_EQ(back.lifter.nReadings(), original.lifter.nReadings());
        EXPECT_EQ(back.lifter.mean(), original.lifter.mean());
        EXPECT_TRUE(back.lifter.frozen());
        expectSameActions(original, back);
    }
}

TEST(PolicyExport, TheWeightsAreNumPysArraysOfTorchsLayout) {
    const Policy p = somePolicy(Standardisation::running);
    const fs::path json = scratch("layout.json");
    exportPolicy(p, json);
    const auto arrays = readNpz(fs::path(json).replace_extension(".npz"));
    const Mlp<Real>& net = p.actor.network();
    ASSERT_EQ(arrays.size(), 6u); // W0 b0 W1 b1 W2 b2
    const NpyArray& W1 = arrays.at("W1");
    EXPECT_TRUE(W1.isFloat32);
    EXPECT_EQ(W1.shape, (std::vector<long>{5, 8})); // (out, in), as torch.nn.Linear.weight
    const auto W = net.weight(net.parameters(), 1);
    EXPECT_EQ(W1.values[2 * 8 + 7], W(2, 7));
    EXPECT_EQ(arrays.at("b2").shape, (std::vector<long>{4})); // 2 means, 2 log standard deviations
}

TEST(PolicyExport, ABadDescriptionOrWeightsFileIsRefusedNamingWhere) {
    const fs::path json = scratch("bad.json");
    exportPolicy(somePolicy(Standardisation::running), json);
    std::string text;
    {
        std::ifstream in(json);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    auto writeEdited = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        t.replace(t.find(from), from.size(), to);
        std::ofstream(json) << t;
    };
    writeEdited("\"history\": 4", "\"histroy\": 4");
    EXPECT_TRUE(test::contains(test::errorOf([&] { importPolicy(json); }), "bad.json"));
    EXPECT_TRUE(test::contains(test::errorOf([&] { importPolicy(json); }), "state.history"));
    writeEdited("\"layers\": [20, 8, 5, 4]", "\"layers\": [20, 8, 6, 4]");
    EXPECT_TRUE(test::contains(test::errorOf<IOError>([&] { importPolicy(json); }),
                               "bad.npz: W1 has shape (5, 8), the layers need (6, 8)"));
    writeEdited("\"standardisation\": \"running\"", "\"standardisation\": \"runing\"");
    EXPECT_TRUE(test::contains(test::errorOf([&] { importPolicy(json); }), "state.standardisation"));
}

} // namespace
} // namespace dfdrl::rl
