// lumis::Error: every bad input (scene file, image, flag) is reported by throwing this with the
// file, line, column and what was expected. The command line prints "lumis: error: <what>" and
// exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace lumis {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
    // "file:line:column: message", the form editors and terminals recognise.
    Error(const std::string& file, int line, int column, const std::string& message)
        : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                             ": " + message) {}
};

} // namespace lumis
