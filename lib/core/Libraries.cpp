#include "core/Libraries.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <set>

namespace dfdrl {

namespace {

/// The folder of the shared library holding this function (libdfdrl.so).
std::filesystem::path ownFolder() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&loadLibrary), &info) == 0 || info.dli_fname == nullptr)
        return {};
    return std::filesystem::path(info.dli_fname).parent_path().lexically_normal();
}

} // namespace

void loadLibrary(const std::string& name, const SourceLocation& where) {
    static std::mutex mutex;
    static std::set<std::string> loaded; // by file name
    // "dfdrlRL" and OpenFOAM's spelling "libdfdrlRL.so" name the same library
    if (name.empty() || name.find('/') != std::string::npos)
        throw InputError(where, fmt::format("'{}' is not a library name (a name such as myConditions, or "
                                            "libmyConditions.so, found beside libdfdrl.so or on "
                                            "LD_LIBRARY_PATH)",
                                            name));
    const bool spelledAsFile = name.starts_with("lib") && name.ends_with(".so");
    const std::string file = spelledAsFile ? name : "lib" + name + ".so";
    const std::lock_guard<std::mutex> lock(mutex);
    if (loaded.count(file) > 0)
        return;
    const std::filesystem::path beside = ownFolder() / file;
    void* handle = std::filesystem::exists(beside) ? dlopen(beside.c_str(), RTLD_NOW | RTLD_GLOBAL)
                                                   : dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr)
        throw InputError(where,
                         fmt::format("cannot load the library {} (looked beside {} and on the loader's "
                                     "path): {}",
                                     file, ownFolder().string(), dlerror()));
    using Register = void (*)();
    auto* registration = reinterpret_cast<Register>(dlsym(handle, "dfdrlRegisterLibrary"));
    if (registration == nullptr)
        throw InputError(
            where, fmt::format("the library {} has no dfdrlRegisterLibrary(): not a dfdrl library", file));
    registration();
    loaded.insert(file);
}

} // namespace dfdrl
