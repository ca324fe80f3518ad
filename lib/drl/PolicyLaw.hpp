#pragma once
// The `policy` controller of constant/controlProperties (control/ControlLaw.hpp): a trained agent's
// deterministic action on the lifted sensor state.  It needs the RL module, so it lives in the RL
// library, which a flow solver loads when a case names it (control/ControlLaw.cpp).
namespace dfdrl {

/// Adds `policy` to controlLaws().
void registerPolicyLaw();

} // namespace dfdrl
