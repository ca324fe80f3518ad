#pragma once
// A boundary condition driven from outside the flow solver by a named scalar control signal
// (the synthetic jets' amplitude, a rotating wall's ω: set by the actuators every time step).
//
// Design: the value lives in the condition itself, so every flow (every VolField) owns its own
// controls and several solvers can run side by side in one process without sharing mutable
// state.  Whoever owns the flow finds the controlled conditions of a field by signal name:
//
//     setControlSignal(flow.U(), "jet", 0.5);    // every condition listening to "jet"
//
// A condition implements this interface next to BoundaryCondition (multiple inheritance), and
// the owner reaches it with dynamic_cast, so the fields and finiteVolume modules need to know
// nothing about who sets the value or why (no RL knowledge here), and the owner nothing about
// the condition's type: what it reports beside the forces comes through report().
#include <string>
#include <vector>

#include "fields/VolField.hpp"

namespace dfdrl {

/// A quantity a controlled condition reports beside the forces (a column of forceCoeffs'
/// coefficient.dat, an entry of the RL environment's info), named for the columns.
struct ControlReport {
    std::string name; // e.g. "Qstar"
    double value = 0.0;
};

class ControlledCondition {
public:
    virtual ~ControlledCondition() = default;

    /// The name of the signal this condition follows (the `signal` key of its patch entry).
    virtual const std::string& signalName() const = 0;
    /// Sets the control value; the condition's reference values follow immediately.
    virtual void setControl(double value) = 0;
    virtual double control() const = 0;
    /// What the condition reports of its current control, given the forces' reference velocity and
    /// length (forceCoeffs' magUInf and lRef): a jet its normalised flow rate Q*, a rotating wall ω.
    virtual ControlReport report(double referenceVelocity, double referenceLength) const = 0;
};

/// The controlled conditions of `field` (patch order), optionally only those following `signal`.
inline std::vector<ControlledCondition*> controlledConditions(VolField& field,
                                                              const std::string& signal = "") {
    std::vector<ControlledCondition*> found;
    for (Label p = 0; p < static_cast<Label>(field.mesh().patches().size()); ++p)
        if (auto* c = dynamic_cast<ControlledCondition*>(field.condition(p)))
            if (signal.empty() || c->signalName() == signal)
                found.push_back(c);
    return found;
}

/// Sets `value` on every condition of `field` following `signal`; returns how many there were
/// (0 usually means a misspelt signal name: callers should treat it as an error).
inline int setControlSignal(VolField& field, const std::string& signal, double value) {
    int n = 0;
    for (ControlledCondition* c : controlledConditions(field, signal)) {
        c->setControl(value);
        ++n;
    }
    return n;
}

} // namespace dfdrl
