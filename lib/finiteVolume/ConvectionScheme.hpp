#pragma once
// The face value u_f of the convected velocity in Σ_f φ_f u_f (fvSchemes' `div(phi,U)`), by
// OpenFOAM's names.  C is the face's upwind cell (φ_f ≥ 0: the owner), D the other, w the linear
// weight of the owner, d = x_D − x_C:
//
//   linear            w u_P + (1 − w) u_N: central, second order, unbounded
//   linearUpwind      u_C + ∇u_C·(x_f − x_C): the upwind value extrapolated, second order, unbounded
//   LUST              0.75 linear + 0.25 linearUpwind (Weller's blend for eddy-resolving runs)
//   limitedLinearV k  linear where the profile is smooth, upwind where it is not:
//                       u_f = u_C + ψ (u_linear − u_C),  ψ = max(0, min(2r/k, 1)),
//                       r = 2 (d·∇u_C)·(u_D − u_C) / |u_D − u_C|² − 1,
//                     one ψ per face from the velocity difference's direction (OpenFOAM's
//                     NVD/TVD limiter of Sweby's form for vectors), k ∈ (0, 1]: 1 the most
//                     accurate, smaller limits sooner.  u_f lies between u_C and u_linear, so
//                     between the face's two cell values: bounded.
#include <algorithm>
#include <string>

#include "core/Types.hpp"

namespace dfdrl {

enum class ConvectionKind { linear, linearUpwind, LUST, limitedLinearV };

struct ConvectionScheme {
    ConvectionKind kind = ConvectionKind::linear;
    double k = 1.0; // limitedLinearV's coefficient

    /// "linear", "linearUpwind", "LUST" (either optionally followed by OpenFOAM's `grad(U)`) or
    /// "limitedLinearV <k>"; an InputError (listing them) otherwise.
    static ConvectionScheme parse(const std::string& spec);
    std::string name() const;
    /// Whether the face values use the cells' velocity gradient.
    bool needsGradient() const { return kind != ConvectionKind::linear; }
};

/// The part of a scheme that semi-implicit convection takes implicitly (solvers/IncompressibleFlow.hpp):
/// u_f ≈ wP u_P + wN u_N with the central weights (w, 1 − w) for linear and LUST, the upwind ones for
/// linearUpwind and limitedLinearV (whose corrections to it are deferred); fromP: the flux leaves P.
struct ImplicitWeights {
    double owner, neighbour;
};
inline ImplicitWeights implicitWeights(ConvectionKind kind, double w, bool fromP) {
    if (kind == ConvectionKind::linear || kind == ConvectionKind::LUST)
        return {w, 1.0 - w};
    return fromP ? ImplicitWeights{1.0, 0.0} : ImplicitWeights{0.0, 1.0};
}

/// u_f of NC components on one internal face between the owner P and the neighbour N.  uP, uN: their
/// values; w: the owner's linear weight; fromP: whether the flux leaves P (P is upwind); gC[i]: the
/// upwind cell's gradient of component i; toFace = x_f − x_C, d = x_D − x_C.  The linear part is taken
/// in owner–neighbour order whatever the flux's sign, so that linear is the same sum as ever.
template <ConvectionKind K, int NC>
inline void convectedFaceValue(const double* uP, const double* uN, double w, bool fromP,
                               const double* const* gC, const Vector& toFace, const Vector& d, double k,
                               double* uf) {
    double lin[NC];
    for (int i = 0; i < NC; ++i)
        lin[i] = w * uP[i] + (1.0 - w) * uN[i];
    if constexpr (K == ConvectionKind::linear) {
        for (int i = 0; i < NC; ++i)
            uf[i] = lin[i];
        return;
    }
    const double* uC = fromP ? uP : uN;
    const double* uD = fromP ? uN : uP;
    if constexpr (K == ConvectionKind::linearUpwind || K == ConvectionKind::LUST) {
        for (int i = 0; i < NC; ++i) {
            const double up = uC[i] + gC[i][0] * toFace[0] + gC[i][1] * toFace[1] + gC[i][2] * toFace[2];
            uf[i] = K == ConvectionKind::LUST ? 0.75 * lin[i] + 0.25 * up : up;
        }
    } else {
        double along = 0.0, jump2 = 0.0;
        for (int i = 0; i < NC; ++i) {
            const double jump = uD[i] - uC[i];
            along += (gC[i][0] * d[0] + gC[i][1] * d[1] + gC[i][2] * d[2]) * jump;
            jump2 += jump * jump;
        }
        // where u_D = u_C the face value is u_C whatever ψ
        const double r = jump2 > 0.0 ? 2.0 * along / jump2 - 1.0 : 1.0;
        const double psi = std::max(0.0, std::min(2.0 * r / k, 1.0));
        for (int i = 0; i < NC; ++i)
            uf[i] = uC[i] + psi * (lin[i] - uC[i]);
    }
}

} // namespace dfdrl
