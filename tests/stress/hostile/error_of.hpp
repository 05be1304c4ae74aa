#pragma once
/// \file error_of.hpp
/// \brief What the hostile-input suites share: the message of an input that must be refused.

#include <string>

#include <gtest/gtest.h>

#include "motor/error.hpp"

namespace hostile {

/// Runs `f`, which must throw motor::Error; returns its message (and fails the test, with
/// an empty message, when `f` accepts its input).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const motor::Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted";
    return "";
}

}  // namespace hostile
