// The case's Time: its clock steps as origin + n Δt, and the schedule's queries are the combinations
// the time loop used to write out by hand.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"

#include "io/Dictionary.hpp"
#include "io/Time.hpp"

using namespace dfdrl;
using dfdrl::test::contains;
using dfdrl::test::errorOf;

TEST(Time, StepsAreOriginPlusIndexTimesDeltaT) {
    Time time(0.1);
    EXPECT_EQ(time.value(), 0.0);
    EXPECT_EQ(time.timeIndex(), 0);
    EXPECT_EQ(time.nextValue(), 0.1);
    for (int n = 1; n <= 30; ++n) {
        time.increment();
        EXPECT_EQ(time.timeIndex(), n);
        EXPECT_EQ(time.value(), static_cast<double>(n) * 0.1); // not a sum of steps
    }
    // A start between steps keeps its offset; one within 1e-9 Δt of a step is the step.
    time.setTime(0.25, 2);
    EXPECT_EQ(time.value(), 0.25);
    time.increment();
    // origin 0.05 + 3 Δt, to the last bit only where the compiler does not fuse it into one FMA
    EXPECT_DOUBLE_EQ(time.value(), 0.35);
    time.setTime(0.3 + 1e-12, 3);
    EXPECT_EQ(time.value(), 0.3 + 1e-12);
    EXPECT_EQ(time.nextValue(), 4 * 0.1);
    EXPECT_EQ(time.stepTime(7), 7 * 0.1);
    EXPECT_EQ(time.nearestIndex(0.29), 3);
}

TEST(Time, ReadsTheScheduleOfControlDict) {
    const Dictionary d =
        Dictionary::fromString("application: cylinderFoamDRL\nstartFrom: startTime\nstartTime: 0\n"
                               "endTime: 1\ndeltaT: 0.01\nwriteInterval: 0.25\n"
                               "reportInterval: 7\ntimePrecision: 3\nstopAt: steadyState\n"
                               "steadyState:\n  tolerance: 1.0e-5\n",
                               "system/controlDict");
    Time time = Time::read(d);
    EXPECT_NO_THROW(d.checkAllRead());
    EXPECT_EQ(time.deltaT(), 0.01);
    EXPECT_EQ(time.startFrom(), "startTime");
    EXPECT_EQ(time.endTime(), 1.0);
    EXPECT_EQ(time.reportInterval(), 7);
    EXPECT_EQ(time.stepsToEnd(), 100);
    EXPECT_EQ(time.writeEvery(), 25);
    EXPECT_TRUE(time.isWriteStep());
    time.setTime(0.24, 24);
    EXPECT_FALSE(time.isWriteStep());
    EXPECT_EQ(time.stepsToEnd(), 76);
    time.increment();
    EXPECT_TRUE(time.isWriteStep());
    EXPECT_EQ(time.timeName(), "0.25");
    EXPECT_EQ(time.timeName(1.0 / 3.0), "0.333");
    EXPECT_TRUE(time.isSteady(1e-5));
    EXPECT_FALSE(time.isSteady(2e-5));
    EXPECT_FALSE(Time(0.01).isSteady(0.0)); // stopAt endTime
}

TEST(Time, ErrorsNameFileLineAndKey) {
    const auto read = [](const std::string& text) {
        return errorOf([&] { Time::read(Dictionary::fromString(text, "system/controlDict")); });
    };
    EXPECT_TRUE(contains(read("startTime: 2\nendTime: 1\ndeltaT: 0.1\nwriteInterval: 1\n"),
                         "system/controlDict:2:endTime: endTime 1 must be after startTime 2"));
    EXPECT_TRUE(contains(read("endTime: 1\ndeltaT: 0\nwriteInterval: 1\n"), "system/controlDict:2:deltaT"));

    const Time tooFine = Time::read(
        Dictionary::fromString("endTime: 1\ndeltaT: 1.0e-13\nwriteInterval: 1\n", "system/controlDict"));
    EXPECT_TRUE(contains(errorOf([&] { tooFine.checkStepCount(0.0); }),
                         "system/controlDict:2:deltaT: deltaT 1e-13 makes more than 1e+12 steps"));
    const Time coarseNames = Time::read(Dictionary::fromString(
        "endTime: 1\ndeltaT: 0.01\nwriteInterval: 0.01\ntimePrecision: 1\n", "system/controlDict"));
    EXPECT_TRUE(contains(errorOf([&] { coarseNames.checkTimePrecision(0.0); }),
                         "system/controlDict:4:timePrecision: 1 significant digits cannot tell the times"));
    const Time twoDigits = Time::read(Dictionary::fromString(
        "endTime: 1\ndeltaT: 0.01\nwriteInterval: 0.01\ntimePrecision: 2\n", "system/controlDict"));
    EXPECT_NO_THROW(twoDigits.checkTimePrecision(0.0)); // 0.01, 0.02, ..., 0.99, 1
}
