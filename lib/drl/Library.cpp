// The RL library's entry for core/Libraries.hpp: what it adds to the flow library's registries when
// a flow solver loads it.
#include "drl/PolicyLaw.hpp"

extern "C" void dfdrlRegisterLibrary() {
    dfdrl::registerPolicyLaw();
}
