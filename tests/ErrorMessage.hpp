#pragma once
// The message of the error a test provokes: what() of the E that f throws, or a marker naming
// the absence, which no expected message contains.
#include <functional>
#include <string>

#include "core/Error.hpp"

namespace dfdrl::test {

template <class E = InputError>
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "(nothing thrown of the expected type)";
}

} // namespace dfdrl::test
