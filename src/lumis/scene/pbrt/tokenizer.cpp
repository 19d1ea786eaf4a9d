#include "lumis/scene/pbrt/tokenizer.h"

#include "lumis/math/error.h"

namespace lumis::pbrt {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// A word ends where a blank, a quote, a bracket or a comment begins.
bool ends_word(char c) { return is_blank(c) || c == '"' || c == '[' || c == ']' || c == '#'; }

} // namespace

void Tokenizer::fail(const Token& at, const std::string& message) const {
    throw Error(file_, at.line, at.column, message);
}

const Token& Tokenizer::peek() {
    if (!peeked_) peeked_ = scan();
    return *peeked_;
}

Token Tokenizer::next() {
    if (peeked_) {
        Token t = *peeked_;
        peeked_.reset();
        return t;
    }
    return scan();
}

void Tokenizer::skip_blanks_and_comments() {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++line_;
            line_start_ = ++pos_;
        } else if (is_blank(c)) {
            ++pos_;
        } else if (c == '#') {
            while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        } else {
            return;
        }
    }
}

Token Tokenizer::scan() {
    skip_blanks_and_comments();
    Token t;
    t.line = line_;
    t.column = static_cast<int>(pos_ - line_start_) + 1;
    if (pos_ == text_.size()) return t; // Kind::end
    const char c = text_[pos_];
    if (c == '"') return scan_string(t);
    if (c == '[' || c == ']') {
        t.kind = c == '[' ? Token::Kind::open : Token::Kind::close;
        t.text = text_.substr(pos_++, 1);
        return t;
    }
    const size_t start = pos_;
    while (pos_ < text_.size() && !ends_word(text_[pos_])) ++pos_;
    t.kind = Token::Kind::word;
    t.text = text_.substr(start, pos_ - start);
    return t;
}

// A string ends at the next unescaped quote on the same line; pbrt-v4 does not let a string span
// lines, so a newline before the quote means the quote is missing.
Token Tokenizer::scan_string(Token t) {
    t.kind = Token::Kind::string;
    const size_t start = ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') {
        if (text_[pos_] == '\\') {
            t.escaped = true;
            if (pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n') ++pos_;
        }
        ++pos_;
    }
    if (pos_ == text_.size() || text_[pos_] != '"')
        fail(t, "unterminated string (no closing '\"' on its line)");
    t.text = text_.substr(start, pos_ - start);
    ++pos_;
    return t;
}

std::string Tokenizer::string_value(const Token& t) const {
    if (!t.escaped) return std::string(t.text);
    std::string s;
    s.reserve(t.text.size());
    for (size_t i = 0; i < t.text.size(); ++i) {
        if (t.text[i] != '\\') {
            s += t.text[i];
            continue;
        }
        // The scanner keeps a backslash's next byte in the string, so i + 1 is in range.
        switch (const char e = t.text[++i]) {
        case 'b':
            s += '\b';
            break;
        case 'f':
            s += '\f';
            break;
        case 'n':
            s += '\n';
            break;
        case 'r':
            s += '\r';
            break;
        case 't':
            s += '\t';
            break;
        case '\\':
        case '\'':
        case '"':
            s += e;
            break;
        default:
            fail(t, std::string("unknown escape '\\") + e + "' in string");
        }
    }
    return s;
}

std::string Tokenizer::describe(const Token& t) {
    if (t.kind == Token::Kind::end) return "end of file";
    // Appended piece by piece: g++ 12 warns (-Wrestrict, falsely) on "'" + std::string(...).
    const bool str = t.kind == Token::Kind::string;
    std::string s = str ? "string \"" : "'";
    s.append(t.text);
    s += str ? '"' : '\'';
    return s;
}

} // namespace lumis::pbrt
