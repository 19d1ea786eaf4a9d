// The grammar of pbrt-v4's scene files (https://pbrt.org/fileformat-v4):
//
//   file      := directive*
//   directive := Name argument* parameter*
//   parameter := "type name" value
//   value     := number | "string" | true | false | [ (number | "string" | true | false)* ]
//
// Each directive has fixed arguments (Translate: 3 numbers; Shape: a quoted type); those that
// take parameters read every quoted string that follows as a parameter declaration. The parser
// checks the grammar, the types and the value counts of parameters; what a directive means is the
// ParserTarget's business.
#include "lumis/scene/pbrt/parser.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/tokenizer.h"

namespace lumis::pbrt {

namespace {

namespace fs = std::filesystem;

// An Include that includes itself would recurse until the stack overflows; real scenes nest a
// handful of files deep.
constexpr int kMaxIncludeDepth = 64;

struct TypeSpelling {
    std::string_view name;
    ParamType type;
};
// The spellings pbrt-v4 accepts, the pbrt-v3 aliases (point, vector, normal3, color) included.
constexpr TypeSpelling kTypeSpellings[] = {
    {"integer", ParamType::integer},
    {"float", ParamType::real},
    {"point2", ParamType::point2},
    {"vector2", ParamType::vector2},
    {"point3", ParamType::point3},
    {"point", ParamType::point3},
    {"vector3", ParamType::vector3},
    {"vector", ParamType::vector3},
    {"normal", ParamType::normal},
    {"normal3", ParamType::normal},
    {"rgb", ParamType::rgb},
    {"color", ParamType::rgb},
    {"blackbody", ParamType::blackbody},
    {"spectrum", ParamType::spectrum},
    {"string", ParamType::string},
    {"bool", ParamType::boolean},
    {"texture", ParamType::texture},
};

std::optional<ParamType> type_from_name(std::string_view name) {
    for (const TypeSpelling& s : kTypeSpellings)
        if (s.name == name) return s.type;
    return std::nullopt;
}

// A bare word as a number, if all of it is one. std::from_chars takes no leading '+'.
std::optional<double> to_number(std::string_view s) {
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

// How a token is named in a message: a bare word that reads as a number is called one.
std::string found(const Token& t) {
    if (t.kind == Token::Kind::word && to_number(t.text)) return "number " + std::string(t.text);
    return Tokenizer::describe(t);
}

// "float fov" → {"float", "fov"}; any other number of words is an error, reported by the caller.
std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> w;
    size_t i = 0;
    while (true) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        if (i == s.size()) return w;
        const size_t start = i;
        while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
        w.push_back(s.substr(start, i - start));
    }
}

std::optional<std::string> read_whole_file(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) { // a pipe has no size to seek to: read it to its end
        in.clear();
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
    std::string text(static_cast<size_t>(size), '\0');
    in.seekg(0);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (!in) return std::nullopt;
    return text;
}

// The parser of one file; an Include makes another, one level deeper.
class FileParser {
  public:
    FileParser(std::string_view text, std::string file, fs::path directory, int depth,
               ParserTarget& target)
        : tz_(text, std::move(file)), directory_(std::move(directory)), depth_(depth),
          target_(target) {}

    void run() {
        while (tz_.peek().kind != Token::Kind::end) directive(tz_.next());
    }

  private:
    using Handler = void (*)(FileParser&, const FileLocation&);
    struct Directive {
        std::string_view name;
        Handler run;
    };
    static const Directive* find_directive(std::string_view name);
    void directive(const Token& t);

    // Arguments of directives.
    std::string read_string(std::string_view directive);
    double read_number(std::string_view directive, int count);
    template <size_t N>
    std::array<double, N> read_numbers(std::string_view directive) {
        std::array<double, N> v;
        for (double& x : v) x = read_number(directive, N);
        return v;
    }
    std::array<double, 16> read_matrix(std::string_view directive);
    void option(const FileLocation& loc);
    void attribute(const FileLocation& loc);
    void medium_interface(const FileLocation& loc);
    void active_transform(const FileLocation& loc);
    void include(const FileLocation& loc);

    // Parameter lists.
    ParamList read_params();
    std::pair<ParamType, std::string_view> declaration(const Token& decl);
    Param read_param(const Token& decl);
    void add_value(Param& p, const Token& v, const Token& decl);
    void check_count(const Param& p, const Token& decl);
    std::string quoted(const Token& decl) const { return '"' + tz_.string_value(decl) + '"'; }

    Tokenizer tz_;
    fs::path directory_;
    int depth_;
    ParserTarget& target_;
    std::string_view number_text_; // the last number read, as written (Option passes it on)
};

// Every directive of pbrt-v4, with how its arguments are read. Handlers are lambdas here, in a
// member function's scope, so that they may use the parser's private helpers.
const FileParser::Directive* FileParser::find_directive(std::string_view name) {
    using P = FileParser;
    using L = const FileLocation&;
    static const Directive table[] = {
        {"Identity", [](P& p, L l) { p.target_.identity(l); }},
        {"Translate",
         [](P& p, L l) {
             const auto v = p.read_numbers<3>("Translate");
             p.target_.translate(v[0], v[1], v[2], l);
         }},
        {"Scale",
         [](P& p, L l) {
             const auto v = p.read_numbers<3>("Scale");
             p.target_.scale(v[0], v[1], v[2], l);
         }},
        {"Rotate",
         [](P& p, L l) {
             const auto v = p.read_numbers<4>("Rotate");
             p.target_.rotate(v[0], v[1], v[2], v[3], l);
         }},
        {"LookAt",
         [](P& p, L l) {
             const auto v = p.read_numbers<9>("LookAt");
             p.target_.look_at(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], l);
         }},
        {"CoordinateSystem",
         [](P& p, L l) { p.target_.coordinate_system(p.read_string("CoordinateSystem"), l); }},
        {"CoordSysTransform",
         [](P& p, L l) { p.target_.coord_sys_transform(p.read_string("CoordSysTransform"), l); }},
        {"Transform", [](P& p, L l) { p.target_.transform(p.read_matrix("Transform"), l); }},
        {"ConcatTransform",
         [](P& p, L l) { p.target_.concat_transform(p.read_matrix("ConcatTransform"), l); }},
        {"ReverseOrientation", [](P& p, L l) { p.target_.reverse_orientation(l); }},
        {"ActiveTransform", [](P& p, L l) { p.active_transform(l); }},
        {"TransformTimes",
         [](P& p, L l) {
             const auto v = p.read_numbers<2>("TransformTimes");
             p.target_.transform_times(v[0], v[1], l);
         }},
        {"Option", [](P& p, L l) { p.option(l); }},
        {"ColorSpace", [](P& p, L l) { p.target_.color_space(p.read_string("ColorSpace"), l); }},
        {"Camera",
         [](P& p, L l) {
             auto type = p.read_string("Camera");
             p.target_.camera(type, p.read_params(), l);
         }},
        {"Film",
         [](P& p, L l) {
             auto type = p.read_string("Film");
             p.target_.film(type, p.read_params(), l);
         }},
        {"Sampler",
         [](P& p, L l) {
             auto type = p.read_string("Sampler");
             p.target_.sampler(type, p.read_params(), l);
         }},
        {"PixelFilter",
         [](P& p, L l) {
             auto type = p.read_string("PixelFilter");
             p.target_.pixel_filter(type, p.read_params(), l);
         }},
        {"Integrator",
         [](P& p, L l) {
             auto type = p.read_string("Integrator");
             p.target_.integrator(type, p.read_params(), l);
         }},
        {"Accelerator",
         [](P& p, L l) {
             auto type = p.read_string("Accelerator");
             p.target_.accelerator(type, p.read_params(), l);
         }},
        {"MakeNamedMedium",
         [](P& p, L l) {
             auto name = p.read_string("MakeNamedMedium");
             p.target_.make_named_medium(name, p.read_params(), l);
         }},
        {"MediumInterface", [](P& p, L l) { p.medium_interface(l); }},
        {"WorldBegin", [](P& p, L l) { p.target_.world_begin(l); }},
        // pbrt-v3 closed the world; pbrt-v4 ends it at the end of the file.
        {"WorldEnd", [](P&, L) {}},
        {"AttributeBegin", [](P& p, L l) { p.target_.attribute_begin(l); }},
        {"AttributeEnd", [](P& p, L l) { p.target_.attribute_end(l); }},
        {"Attribute", [](P& p, L l) { p.attribute(l); }},
        {"TransformBegin", [](P& p, L l) { p.target_.transform_begin(l); }},
        {"TransformEnd", [](P& p, L l) { p.target_.transform_end(l); }},
        {"Texture",
         [](P& p, L l) {
             auto name = p.read_string("Texture");
             auto value_type = p.read_string("Texture");
             auto texture_class = p.read_string("Texture");
             p.target_.texture(name, value_type, texture_class, p.read_params(), l);
         }},
        {"Material",
         [](P& p, L l) {
             auto type = p.read_string("Material");
             p.target_.material(type, p.read_params(), l);
         }},
        {"MakeNamedMaterial",
         [](P& p, L l) {
             auto name = p.read_string("MakeNamedMaterial");
             p.target_.make_named_material(name, p.read_params(), l);
         }},
        {"NamedMaterial",
         [](P& p, L l) { p.target_.named_material(p.read_string("NamedMaterial"), l); }},
        {"LightSource",
         [](P& p, L l) {
             auto type = p.read_string("LightSource");
             p.target_.light_source(type, p.read_params(), l);
         }},
        {"AreaLightSource",
         [](P& p, L l) {
             auto type = p.read_string("AreaLightSource");
             p.target_.area_light_source(type, p.read_params(), l);
         }},
        {"Shape",
         [](P& p, L l) {
             auto type = p.read_string("Shape");
             p.target_.shape(type, p.read_params(), l);
         }},
        {"ObjectBegin", [](P& p, L l) { p.target_.object_begin(p.read_string("ObjectBegin"), l); }},
        {"ObjectEnd", [](P& p, L l) { p.target_.object_end(l); }},
        {"ObjectInstance",
         [](P& p, L l) { p.target_.object_instance(p.read_string("ObjectInstance"), l); }},
        {"Include", [](P& p, L l) { p.include(l); }},
        // pbrt-v4 may parse an Import in parallel; read in order it is an Include.
        {"Import", [](P& p, L l) { p.include(l); }},
    };
    for (const Directive& d : table)
        if (d.name == name) return &d;
    return nullptr;
}

void FileParser::directive(const Token& t) {
    if (t.kind != Token::Kind::word) tz_.fail(t, "expected a directive, found " + found(t));
    const Directive* d = find_directive(t.text);
    if (!d) tz_.fail(t, "unknown directive '" + std::string(t.text) + "'");
    d->run(*this, tz_.location(t));
}

std::string FileParser::read_string(std::string_view directive) {
    const Token t = tz_.next();
    if (t.kind != Token::Kind::string)
        tz_.fail(t, std::string(directive) + " expects a quoted string, found " + found(t));
    return tz_.string_value(t);
}

double FileParser::read_number(std::string_view directive, int count) {
    const Token t = tz_.next();
    const auto v = t.kind == Token::Kind::word ? to_number(t.text) : std::nullopt;
    if (!v)
        tz_.fail(t, std::string(directive) + " expects " + std::to_string(count) +
                        " numbers, found " + found(t));
    return *v;
}

// pbrt-v4 writes the 16 numbers of Transform and ConcatTransform in brackets.
std::array<double, 16> FileParser::read_matrix(std::string_view directive) {
    const std::string what = std::string(directive) + " expects '[' and 16 numbers and ']', found ";
    const Token open = tz_.next();
    if (open.kind != Token::Kind::open) tz_.fail(open, what + found(open));
    const auto m = read_numbers<16>(directive);
    const Token close = tz_.next();
    if (close.kind != Token::Kind::close) tz_.fail(close, what + found(close));
    return m;
}

// Option "bool disablepixeljitter" true: a typed name and one value, passed on as written.
void FileParser::option(const FileLocation& loc) {
    const Token decl = tz_.next();
    if (decl.kind != Token::Kind::string)
        tz_.fail(decl, "Option expects a quoted \"type name\", found " + found(decl));
    const std::string_view name = declaration(decl).second;
    const Param p = read_param(decl); // checks the value against the declared type
    if (p.numbers.size() + p.strings.size() + p.bools.size() != 1)
        tz_.fail(decl, "Option " + quoted(decl) + " expects one value");
    std::string value;
    if (!p.strings.empty())
        value = p.strings[0];
    else if (!p.bools.empty())
        value = p.bools[0] ? "true" : "false";
    else
        value = number_text_;
    target_.option(std::string(name), value, loc);
}

void FileParser::attribute(const FileLocation& loc) {
    const Token t = tz_.peek();
    const std::string target = read_string("Attribute");
    if (target != "shape" && target != "light" && target != "material" && target != "medium" &&
        target != "texture")
        tz_.fail(t, "Attribute expects \"shape\", \"light\", \"material\", \"medium\" or "
                    "\"texture\", found " +
                        found(t));
    target_.attribute(target, read_params(), loc);
}

// One name stands for both sides.
void FileParser::medium_interface(const FileLocation& loc) {
    const std::string inside = read_string("MediumInterface");
    const std::string outside =
        tz_.peek().kind == Token::Kind::string ? read_string("MediumInterface") : inside;
    target_.medium_interface(inside, outside, loc);
}

void FileParser::active_transform(const FileLocation& loc) {
    const Token t = tz_.next();
    if (t.kind != Token::Kind::word ||
        (t.text != "StartTime" && t.text != "EndTime" && t.text != "All"))
        tz_.fail(t, "ActiveTransform expects StartTime, EndTime or All, found " + found(t));
    target_.active_transform(std::string(t.text), loc);
}

void FileParser::include(const FileLocation& loc) {
    fs::path path = read_string("Include");
    if (path.is_relative()) path = directory_ / path;
    const auto fail = [&](const std::string& message) {
        throw Error(loc.file, loc.line, loc.column, message);
    };
    if (depth_ + 1 >= kMaxIncludeDepth)
        fail("Include nested " + std::to_string(kMaxIncludeDepth) +
             " files deep (an include cycle?) at '" + path.string() + "'");
    const auto text = read_whole_file(path.string());
    if (!text) fail("cannot open included file '" + path.string() + "'");
    FileParser(*text, path.string(), path.parent_path(), depth_ + 1, target_).run();
}

ParamList FileParser::read_params() {
    std::vector<Param> params;
    while (tz_.peek().kind == Token::Kind::string) {
        const Token decl = tz_.next();
        Param p = read_param(decl);
        for (const Param& q : params)
            if (q.name == p.name)
                tz_.fail(decl, "parameter \"" + p.name + "\" given twice (first at line " +
                                   std::to_string(q.location.line) + ")");
        params.push_back(std::move(p));
    }
    return ParamList(std::move(params));
}

std::pair<ParamType, std::string_view> FileParser::declaration(const Token& decl) {
    if (decl.escaped) tz_.fail(decl, "parameter declaration " + quoted(decl) + " holds an escape");
    const auto w = words(decl.text);
    if (w.size() != 2)
        tz_.fail(decl, "parameter declaration " + quoted(decl) +
                           (w.size() < 2 ? " needs a type and a name"
                                         : " has more words than a type and a name"));
    const auto type = type_from_name(w[0]);
    if (!type)
        tz_.fail(decl, "unknown parameter type '" + std::string(w[0]) + "' in " + quoted(decl));
    return {*type, w[1]};
}

Param FileParser::read_param(const Token& decl) {
    Param p;
    const auto [type, name] = declaration(decl);
    p.type = type;
    p.name = name;
    p.location = tz_.location(decl);
    const Token first = tz_.next();
    if (first.kind == Token::Kind::end)
        tz_.fail(decl, "expected a value for " + quoted(decl) + " before end of file");
    if (first.kind != Token::Kind::open) {
        add_value(p, first, decl);
    } else {
        for (Token v = tz_.next(); v.kind != Token::Kind::close; v = tz_.next()) {
            if (v.kind == Token::Kind::end)
                tz_.fail(first, "expected ']' before end of file (the list of " + quoted(decl) +
                                    " opens here)");
            add_value(p, v, decl);
        }
    }
    check_count(p, decl);
    return p;
}

void FileParser::add_value(Param& p, const Token& v, const Token& decl) {
    const auto number = v.kind == Token::Kind::word ? to_number(v.text) : std::nullopt;
    switch (p.type) {
    case ParamType::string:
    case ParamType::texture:
        if (v.kind != Token::Kind::string)
            tz_.fail(v, quoted(decl) + " expects a quoted string, found " + found(v));
        p.strings.push_back(tz_.string_value(v));
        return;
    case ParamType::boolean: {
        const std::string_view t = v.text;
        const bool word_or_string = v.kind == Token::Kind::word || v.kind == Token::Kind::string;
        if (!word_or_string || (t != "true" && t != "false"))
            tz_.fail(v, quoted(decl) + " expects true or false, found " + found(v));
        p.bools.push_back(t == "true");
        return;
    }
    case ParamType::spectrum:
        // A spectrum is wavelength-value pairs or the name of one (built in, or a file).
        if (v.kind == Token::Kind::string) {
            p.strings.push_back(tz_.string_value(v));
            return;
        }
        break;
    default:
        break;
    }
    if (!number) tz_.fail(v, quoted(decl) + " expects numbers, found " + found(v));
    if (p.type == ParamType::integer &&
        (*number != std::floor(*number) || std::abs(*number) > INT_MAX))
        tz_.fail(v, quoted(decl) + " expects integers, found " + found(v));
    number_text_ = v.text;
    p.numbers.push_back(*number);
}

void FileParser::check_count(const Param& p, const Token& decl) {
    const size_t n = p.numbers.size() + p.strings.size() + p.bools.size();
    const auto fail = [&](const std::string& expected) {
        tz_.fail(decl, quoted(decl) + " expects " + expected + ", got " + std::to_string(n));
    };
    if (n == 0) tz_.fail(decl, quoted(decl) + " has no values");
    switch (p.type) {
    case ParamType::rgb:
        if (n != 3) fail("3 values");
        break;
    case ParamType::blackbody: // pbrt-v4: the temperature alone (pbrt-v3 added a scale)
    case ParamType::texture:
        if (n != 1) fail("1 value");
        break;
    case ParamType::point2:
    case ParamType::vector2:
        if (n % 2 != 0) fail("a multiple of 2 values");
        break;
    case ParamType::point3:
    case ParamType::vector3:
    case ParamType::normal:
        if (n % 3 != 0) fail("a multiple of 3 values");
        break;
    case ParamType::spectrum:
        if (!p.strings.empty() && n != 1) fail("one named spectrum or file name, or numbers only");
        if (p.strings.empty() && n % 2 != 0) fail("wavelength-value pairs (an even count)");
        break;
    default:
        break;
    }
}

} // namespace

void parse_string(std::string_view text, ParserTarget& target, const std::string& name,
                  const std::string& directory) {
    FileParser(text, name, directory, 0, target).run();
    target.end_of_files();
}

void parse_file(const std::string& path, ParserTarget& target) {
    const auto text = read_whole_file(path);
    if (!text) throw Error("cannot open scene file '" + path + "'");
    FileParser(*text, path, fs::path(path).parent_path(), 0, target).run();
    target.end_of_files();
}

} // namespace lumis::pbrt
