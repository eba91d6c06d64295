#pragma once

#include <new>

#include "core/error.h"
#include "glint/error.h"

namespace glint::api {

// Runs `f`, turning glint's InputError into the API's Error with the same message, so that no
// internal type crosses the API.
template <typename F>
auto with_errors(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError& e) {
        throw Error(e.what());
    }
}

}  // namespace glint::api
