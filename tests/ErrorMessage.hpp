#pragma once
// The message of the error a test provokes: what() of the E that f throws, or a marker naming
// the absence, which no expected message contains.
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "core/Error.hpp"

namespace dfdrl::test {

template <class E = InputError> std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "(nothing thrown of the expected type)";
}

/// Whether `message` contains `part`, saying both when not.
inline ::testing::AssertionResult contains(const std::string& message, const std::string& part) {
    if (message.find(part) != std::string::npos)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << part << "'";
}

} // namespace dfdrl::test
