#pragma once
// A wall rotating about an axis: OpenFOAM's rotatingWallVelocity, with its rotation rate ω set
// from outside as a control signal (a rotating cylinder as an actuator).
//
// A fixedValue-like condition (w = 1) whose face velocity is the rigid rotation's at the face
// centre x_f, less its part normal to the face:
//
//     u_f = v_f − (n_f · v_f) n_f,     v_f = ω â × (x_f − origin),   â = axis / |axis|,
//
// so that the wall carries no flux even where it is not exactly a circle about the axis (OpenFOAM
// removes the normal part for the same reason).  On a circle about the origin u_f = v_f: tangential,
// |u_f| = ω r.  ω [rad/s] is positive anticlockwise about `axis` (right-hand rule): about +z, a
// cylinder in a flow along +x with ω > 0 moves against the flow at its top and with it at its
// bottom, and its lift is negative (the Magnus effect; tests/drl/TwoActuatorsTest.cpp).
//
// ω is the control value of the ControlledCondition interface (fields/ControlledCondition.hpp),
// of the signal named by `signal` (default: the patch's name, so that several walls rotate
// independently); it reports {"omega", ω} (coefficient.dat's `omega_<patch>` column).
//
// Usage (0/U); OpenFOAM reads the written time folders' entries as its own rotatingWallVelocity
// (which ignores `signal`):
//     cylinder
//     {
//         type            rotatingWallVelocity;
//         origin          (0.2 0.2 0);   // a point on the axis [m]                            (required)
//         axis            (0 0 1);       // its direction; normal to the plane of a 2D mesh     (required)
//         omega           0;             // ω [rad/s], a number; written with each time folder  (required)
//         signal          cylinder;      // control signal name                (default: the patch name)
//     }
#include <memory>
#include <string>

#include "fields/ControlledCondition.hpp"
#include "fields/VolField.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl {

struct RotatingWallSettings {
    Vector origin = Vector::Zero();
    Vector axis{0, 0, 1}; // as given; normalised where used
    double omega = 0.0;   // [rad/s]
    std::string signal;
};

class RotatingWallCondition : public BoundaryCondition, public ControlledCondition {
public:
    /// Throws InputError for a zero axis, or an axis that is not normal to the plane of a 2D mesh (the
    /// rotation would blow out of the plane).
    RotatingWallCondition(const PolyMesh& mesh, Label patch, const RotatingWallSettings& settings);

    std::string type() const override { return "rotatingWallVelocity"; }
    std::vector<std::pair<std::string, std::string>> entries() const override;

    const std::string& signalName() const override { return settings_.signal; }
    void setControl(double omega) override;
    double control() const override { return settings_.omega; }
    /// {"omega", ω}.
    ControlReport report(double, double) const override { return {"omega", settings_.omega}; }

    const RotatingWallSettings& settings() const { return settings_; }

private:
    RotatingWallSettings settings_;
    Eigen::MatrixXd unitVelocity_; // face velocities for ω = 1 (rows: faces)
};

/// Builds a rotatingWallVelocity condition from a patch entry (keys above); errors name file:line:key.
std::unique_ptr<BoundaryCondition> readRotatingWallCondition(const PolyMesh& mesh, Label patch,
                                                             int nComponents, const foam::Dict& dict);

} // namespace dfdrl
