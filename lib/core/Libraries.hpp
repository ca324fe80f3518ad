#pragma once
// Libraries loaded by a running application (dlopen), as OpenFOAM loads the `libs` of a case: the
// flow solver links only the flow library and loads the RL library when a case asks for a trained
// controller, and loads the libraries a case lists in controlDict's `libs`.  A library is named
// without prefix and suffix ("dfdrlRL" is libdfdrlRL.so) or as its file (libdfdrlRL.so), and is
// looked for beside libdfdrl.so first (so a build or an install loads its own copy), then where the
// dynamic loader looks.  Once loaded, its `extern "C" void dfdrlRegisterLibrary()` adds what it
// provides to the registries; loading a library twice, or one the program already links, registers
// it once.
#include <string>

#include "core/Error.hpp"

namespace dfdrl {

/// Loads `name` and runs its registration; an InputError at `where` (the key that asked for it)
/// when the library cannot be found or loaded or has no registration function.
void loadLibrary(const std::string& name, const SourceLocation& where);

} // namespace dfdrl
