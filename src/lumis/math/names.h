// NameTable: the one place a category (strategies, heuristics, light sampling, …) maps the names a
// user types, on the command line or in a scene file, to values and back. A typo is answered
// with every valid name. The first name listed for a value is its own; later ones are aliases.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "lumis/math/error.h"

namespace lumis {

template <typename T>
class NameTable {
  public:
    struct Entry {
        std::string_view name;
        T value;
    };

    NameTable(std::string_view category, std::initializer_list<Entry> entries)
        : category_(category), entries_(entries) {}

    T parse(std::string_view name) const {
        for (const Entry& e : entries_)
            if (e.name == name) return e.value;
        throw Error("unknown " + std::string(category_) + " '" + std::string(name) +
                    "' (expected " + expected() + ")");
    }

    std::string_view name(T value) const {
        for (const Entry& e : entries_)
            if (e.value == value) return e.name;
        return "?";
    }

  private:
    // "a, b or c": each value's own name, aliases left out.
    std::string expected() const {
        std::vector<std::string_view> own;
        for (const Entry& e : entries_)
            if (name(e.value) == e.name) own.push_back(e.name);
        std::string list;
        for (size_t i = 0; i < own.size(); ++i) {
            if (i > 0) list += i + 1 == own.size() ? " or " : ", ";
            list += own[i];
        }
        return list;
    }

    std::string_view category_;
    std::vector<Entry> entries_;
};

} // namespace lumis
