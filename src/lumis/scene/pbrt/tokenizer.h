// The tokens of pbrt-v4's scene format (https://pbrt.org/fileformat-v4): quoted strings, `[`, `]`
// and bare words (directive names, numbers, true/false); `#` starts a comment that runs to the end
// of the line. The tokenizer reads a buffer that holds the whole file and hands out views into it,
// so a token costs no allocation: only a string that contains a backslash is copied, to unescape
// it, and only when its value is asked for.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "lumis/scene/pbrt/params.h"

namespace lumis::pbrt {

struct Token {
    enum class Kind : uint8_t { end, word, string, open, close };
    Kind kind = Kind::end;
    bool escaped = false; // a string holding a backslash: its value needs unescaping
    int line = 0, column = 0;
    // A word as written; a string between its quotes, escapes not yet applied.
    std::string_view text;
};

class Tokenizer {
  public:
    // `text` must outlive the tokenizer and its tokens; `file` names it in locations.
    Tokenizer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

    Token next();
    const Token& peek();

    const std::string& file() const { return file_; }
    FileLocation location(const Token& t) const { return {file_, t.line, t.column}; }
    [[noreturn]] void fail(const Token& at, const std::string& message) const;

    // A string token's value with pbrt-v4's escapes applied (\b \f \n \r \t \\ \' \").
    std::string string_value(const Token& t) const;
    // How a token is named in an error message: 'Shape', string "a.ply", '[', end of file.
    static std::string describe(const Token& t);

  private:
    Token scan();
    void skip_blanks_and_comments();
    Token scan_string(Token t);

    std::string_view text_;
    std::string file_;
    size_t pos_ = 0;
    int line_ = 1;
    size_t line_start_ = 0; // offset of the current line's first byte, for columns
    std::optional<Token> peeked_;
};

} // namespace lumis::pbrt
