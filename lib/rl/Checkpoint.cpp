#include "rl/Checkpoint.hpp"

#include "rl/PolicyExport.hpp"

#include <fmt/ranges.h>

namespace dfdrl::rl {

namespace {
void writeLifter(BinaryWriter& out, const StateLifter& lifter) {
    out.beginSection("stateLifter");
    lifter.write(out);
    out.endSection();
}

StateLifter readLifter(BinaryReader& in) {
    in.enterSection("stateLifter");
    StateLifter lifter = StateLifter::read(in);
    in.leaveSection();
    return lifter;
}
} // namespace

void writeCheckpoint(const std::filesystem::path& file, const Agent& agent, const StateLifter& lifter) {
    BinaryWriter out(FileKind::checkpoint);
    out.beginSection("algorithm");
    out.writeString(agent.algorithm());
    out.endSection();
    writeLifter(out, lifter);
    agent.write(out);
    out.commit(file);
}

void readCheckpoint(const std::filesystem::path& file, Agent& agent, StateLifter& lifter) {
    BinaryReader in(file, FileKind::checkpoint);
    std::string algorithm = "SAC"; // the only one before the record
    if (in.nextSectionIs("algorithm")) {
        in.enterSection("algorithm");
        algorithm = in.readString();
        in.leaveSection();
    }
    if (algorithm != agent.algorithm())
        throw InputError(
            fmt::format("{}: the checkpoint was written by a {} agent, but this training's algorithm is "
                        "{}: resume with 'algorithm: {}', or start the {} training in another folder",
                        file.string(), algorithm, agent.algorithm(), algorithm, agent.algorithm()));
    StateLifter stored = readLifter(in);
    if (stored.legacyStandardised())
        throw IOError(fmt::format(
            "{}: written by an older dfdrl with 'standardise: true', whose replay buffer holds states scaled "
            "with statistics that changed while they were stored; it cannot be resumed (start the training "
            "again; its policy file still runs as 'standardisation: running')",
            file.string()));
    if (!stored.sameLayout(lifter))
        throw IOError(fmt::format("{}: the checkpoint's state lifter ({}) does not fit this one ({})",
                                  file.string(), stored.describe(), lifter.describe()));
    agent.read(in);
    lifter = std::move(stored);
}

void writePolicy(const std::filesystem::path& file, const GaussianActor<Real>& actor,
                 const StateLifter& lifter) {
    if (actor.stateSize() != lifter.stateSize())
        throw InputError(fmt::format("policy for {}: the actor takes states of size {}, the lifter makes {}",
                                     file.string(), actor.stateSize(), lifter.stateSize()));
    BinaryWriter out(FileKind::policy);
    out.beginSection("policySizes");
    const std::vector<int>& sizes = actor.network().layerSizes();
    out.write<std::int32_t>(static_cast<std::int32_t>(sizes.size()));
    for (const int n : sizes)
        out.write<std::int32_t>(n);
    out.endSection();
    out.beginSection("actor");
    actor.network().write(out);
    out.endSection();
    writeLifter(out, lifter);
    out.commit(file);
}

Policy readPolicy(const std::filesystem::path& file) {
    if (isExportedPolicy(file))
        return importPolicy(file);
    BinaryReader in(file, FileKind::policy);
    in.enterSection("policySizes");
    const auto count = in.read<std::int32_t>();
    if (count < 2 || count > 1024)
        in.fail(fmt::format("an actor with {} layer sizes", count));
    std::vector<int> sizes(count);
    for (int& n : sizes)
        n = in.read<std::int32_t>();
    if (sizes.back() % 2 != 0)
        in.fail(fmt::format("actor output of {} values (means and log standard deviations come in pairs)",
                            sizes.back()));
    in.leaveSection();

    in.enterSection("actor");
    Rng unused(0); // the parameters are read over the initial ones
    GaussianActor<Real> actor(sizes.front(), sizes.back() / 2,
                              std::vector<int>(sizes.begin() + 1, sizes.end() - 1), unused);
    actor.network().read(in);
    in.leaveSection();

    StateLifter lifter = readLifter(in);
    if (lifter.stateSize() != actor.stateSize() || lifter.nActions() != actor.actionSize())
        in.fail(fmt::format("the lifter ({}) does not fit the actor (state size {}, {} actions)",
                            lifter.describe(), actor.stateSize(), actor.actionSize()));
    lifter.setFrozen(true);
    return {std::move(actor), std::move(lifter)};
}

Policy readPolicy(const std::filesystem::path& file, int observationSize, int actionSize) {
    Policy policy = readPolicy(file);
    if (policy.observationSize() != observationSize || policy.actionSize() != actionSize)
        throw InputError(fmt::format("{}: the policy was trained for {} observations and {} actions, but the "
                                     "environment has {} observations and {} actions",
                                     file.string(), policy.observationSize(), policy.actionSize(),
                                     observationSize, actionSize));
    return policy;
}

void loadPolicy(const std::filesystem::path& file, Agent& agent, StateLifter& lifter) {
    Policy policy = readPolicy(file, lifter.nSensors(), agent.actionSize());
    if (!policy.lifter.sameLayout(lifter) || policy.actor.stateSize() != agent.stateSize())
        throw InputError(
            fmt::format("{}: the policy's state ({}) does not fit this setup ({}, agent state size {})",
                        file.string(), policy.lifter.describe(), lifter.describe(), agent.stateSize()));
    agent.setActor(policy.actor);
    policy.lifter.setFrozen(lifter.frozen());
    lifter = std::move(policy.lifter);
}

} // namespace dfdrl::rl
