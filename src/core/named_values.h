#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/error.h"

namespace glint {

// The names of a closed set of values, as the scene format and the command line spell them:
// one table per enum, next to the enum, read by every parser, help text and error message.
template <typename E>
struct NamedValue {
    const char* name;
    E value;
};

// "a, b, c": for help texts and error messages.
template <typename E, size_t N>
std::string names_of(const NamedValue<E> (&table)[N]) {
    std::string names;
    for (const NamedValue<E>& entry : table)
        names += (names.empty() ? "" : ", ") + std::string(entry.name);
    return names;
}

template <typename E, size_t N>
const char* name_of(const NamedValue<E> (&table)[N], E value) {
    for (const NamedValue<E>& entry : table)
        if (entry.value == value) return entry.name;
    return "?";
}

// The value of a name; nullptr for a name not in the table.
template <typename E, size_t N>
const E* find_named(const NamedValue<E> (&table)[N], std::string_view name) {
    for (const NamedValue<E>& entry : table)
        if (name == entry.name) return &entry.value;
    return nullptr;
}

// "unknown `what` 'name' (available: ...)".
template <typename E, size_t N>
std::string unknown_name_message(const NamedValue<E> (&table)[N], std::string_view name,
                                 const char* what) {
    return "unknown " + std::string(what) + " '" + std::string(name) +
           "' (available: " + names_of(table) + ")";
}

// Throws InputError naming `file` and `place` for a name not in the table.
template <typename E, size_t N>
E parse_named(const NamedValue<E> (&table)[N], std::string_view name, const char* what,
              const std::string& file, const std::string& place) {
    if (const E* value = find_named(table, name)) return *value;
    throw InputError(file, place, unknown_name_message(table, name, what));
}

}  // namespace glint
