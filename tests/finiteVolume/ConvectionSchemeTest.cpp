// Face values of the convection schemes (finiteVolume/ConvectionScheme.hpp): what each gives on a
// step, limitedLinearV bounded by the face's two cells on any data, and the names read from fvSchemes.
#include <gtest/gtest.h>

#include <random>

#include "../ErrorMessage.hpp"
#include "finiteVolume/ConvectionScheme.hpp"

using namespace dfdrl;

namespace {

// Cells at x = 0, 1, 2, 3 on a line, faces midway, the flux along +x; u has two components.
struct Line {
    double u[4][2];
    double g[4][2][3] = {}; // central-difference gradients (one-sided at the ends)
    explicit Line(const double (&values)[4][2]) {
        for (int c = 0; c < 4; ++c)
            for (int i = 0; i < 2; ++i)
                u[c][i] = values[c][i];
        for (int c = 0; c < 4; ++c)
            for (int i = 0; i < 2; ++i)
                g[c][i][0] = c == 0   ? u[1][i] - u[0][i]
                             : c == 3 ? u[3][i] - u[2][i]
                                      : 0.5 * (u[c + 1][i] - u[c - 1][i]);
    }
    // the face between cells c and c + 1 (c the owner and upwind)
    template <ConvectionKind K> std::array<double, 2> face(int c, double k = 1.0) const {
        const double* gC[2] = {g[c][0], g[c][1]};
        double uf[2];
        convectedFaceValue<K, 2>(u[c], u[c + 1], 0.5, true, gC, Vector(0.5, 0, 0), Vector(1, 0, 0), k, uf);
        return {uf[0], uf[1]};
    }
};

} // namespace

// A step from (0, 0) to (1, 0.5) between cells 1 and 2.
TEST(ConvectionScheme, OnAStepOnlyTheLimitedSchemeStaysWithinTheCellValues) {
    const Line step({{0, 0}, {0, 0}, {1, 0.5}, {1, 0.5}});
    // behind the step the upwind extrapolation overshoots: u_C + ∇u_C·(x_f − x_C) = 1 + 0.25
    EXPECT_DOUBLE_EQ(step.face<ConvectionKind::linearUpwind>(2)[0], 1.25);
    EXPECT_DOUBLE_EQ(step.face<ConvectionKind::LUST>(2)[0], 0.75 * 1.0 + 0.25 * 1.25);
    // limitedLinearV: no jump behind the step, so u_C; at the step r = 0, so ψ = 0 and upwind (u_C)
    EXPECT_DOUBLE_EQ(step.face<ConvectionKind::limitedLinearV>(2)[0], 1.0);
    EXPECT_DOUBLE_EQ(step.face<ConvectionKind::limitedLinearV>(1)[0], 0.0);
    EXPECT_DOUBLE_EQ(step.face<ConvectionKind::limitedLinearV>(1)[1], 0.0);
    EXPECT_DOUBLE_EQ(step.face<ConvectionKind::linear>(1)[1], 0.25);
}

// On a linear profile r = 1: limitedLinearV is linear (k = 1), and linearUpwind and LUST are exact too.
TEST(ConvectionScheme, OnALinearProfileEverySchemeIsExact) {
    const Line ramp({{0, 1}, {1, 0.5}, {2, 0}, {3, -0.5}});
    for (int c = 0; c < 3; ++c) {
        const double exact[2] = {c + 0.5, 1.0 - 0.5 * (c + 0.5)};
        for (int i = 0; i < 2; ++i) {
            EXPECT_NEAR(ramp.face<ConvectionKind::linear>(c)[i], exact[i], 1e-15);
            EXPECT_NEAR(ramp.face<ConvectionKind::linearUpwind>(c)[i], exact[i], 1e-15);
            EXPECT_NEAR(ramp.face<ConvectionKind::LUST>(c)[i], exact[i], 1e-15);
            EXPECT_NEAR(ramp.face<ConvectionKind::limitedLinearV>(c)[i], exact[i], 1e-15);
        }
    }
}

// Whatever the values, gradients, weights and geometry, limitedLinearV's face value lies between the
// two cells' values, component by component.
TEST(ConvectionScheme, LimitedLinearVIsBoundedOnRandomData) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> any(-2.0, 2.0), weight(0.0, 1.0);
    for (int trial = 0; trial < 10000; ++trial) {
        double uP[3], uN[3], g[3][3], uf[3];
        const double* gC[3] = {g[0], g[1], g[2]};
        for (int i = 0; i < 3; ++i) {
            uP[i] = any(rng);
            uN[i] = trial % 3 == 0 ? uP[i] : any(rng);
            for (int j = 0; j < 3; ++j)
                g[i][j] = 3.0 * any(rng);
        }
        const bool fromP = trial % 2 == 0;
        const double k = 0.1 + 0.9 * weight(rng);
        convectedFaceValue<ConvectionKind::limitedLinearV, 3>(uP, uN, weight(rng), fromP, gC,
                                                              Vector(any(rng), any(rng), 0),
                                                              Vector(any(rng), any(rng), 0), k, uf);
        for (int i = 0; i < 3; ++i) {
            EXPECT_GE(uf[i], std::min(uP[i], uN[i]) - 1e-15) << trial;
            EXPECT_LE(uf[i], std::max(uP[i], uN[i]) + 1e-15) << trial;
        }
    }
}

TEST(ConvectionScheme, NamesAsInFvSchemes) {
    EXPECT_EQ(ConvectionScheme::parse("linear").name(), "linear");
    EXPECT_EQ(ConvectionScheme::parse("linearUpwind").kind, ConvectionKind::linearUpwind);
    EXPECT_EQ(ConvectionScheme::parse("LUST").kind, ConvectionKind::LUST);
    const ConvectionScheme l = ConvectionScheme::parse("limitedLinearV 0.5");
    EXPECT_EQ(l.kind, ConvectionKind::limitedLinearV);
    EXPECT_EQ(l.k, 0.5);
    EXPECT_EQ(l.name(), "limitedLinearV 0.5");
    EXPECT_FALSE(ConvectionScheme::parse("linear").needsGradient());
    EXPECT_TRUE(ConvectionScheme::parse("LUST").needsGradient());
    const std::string choices =
        "valid choices are: linear, linearUpwind, LUST, limitedLinearV <k> with 0 < k <= 1";
    EXPECT_EQ(test::errorOf([] { ConvectionScheme::parse("upwind"); }),
              "unknown convection scheme 'upwind'; " + choices);
    EXPECT_EQ(test::errorOf([] { ConvectionScheme::parse("limitedLinearV"); }),
              "limitedLinearV needs its coefficient k in (0, 1]: 'limitedLinearV'; " + choices);
    EXPECT_EQ(test::errorOf([] { ConvectionScheme::parse("limitedLinearV 2"); }),
              "limitedLinearV needs its coefficient k in (0, 1]: 'limitedLinearV 2'; " + choices);
    EXPECT_EQ(ConvectionScheme::parse("LUST grad(U)").kind, ConvectionKind::LUST); // OpenFOAM's spelling
    EXPECT_EQ(ConvectionScheme::parse("linearUpwind grad(U)").kind, ConvectionKind::linearUpwind);
    EXPECT_EQ(test::errorOf([] { ConvectionScheme::parse("LUST grad(p)"); }),
              "the gradient of 'grad(p)' is not U's in 'LUST grad(p)'; " + choices);
    EXPECT_EQ(test::errorOf([] { ConvectionScheme::parse("linear 1"); }),
              "unexpected '1' in 'linear 1'; " + choices);
}
