// The PLY reader (ply_reader.h). Why written here rather than taken from a library: Debian 12
// packages no small PLY library (no rply, tinyply or happly); assimp (libassimp-dev) reads PLY
// but builds its own scene graph (aiScene) that would then be copied into a TriangleMesh, and
// loads more slowly than reading the buffer directly.
//
// The whole file is read into memory (through zlib for ".gz"), the header parsed, then each
// element walked in file order by one templated loop per encoding (ASCII, binary with or without
// byte swapping), so no value goes through a virtual call. Two fast paths cover the layouts
// exporters write: fixed-size vertex records (no list property) read at precomputed offsets, and
// faces that are only `uchar count, int/uint indices` in the machine's byte order.
#include "lumis/geometry/ply_reader.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <vector>

#include "lumis/math/error.h"

namespace lumis {
namespace {

enum class Format { ascii, binary_little_endian, binary_big_endian };
enum class Type : uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeName {
    std::string_view name;
    Type type;
};
// The PLY spec's names and the sized aliases most exporters write.
constexpr TypeName kTypeNames[] = {
    {"char", Type::int8},      {"int8", Type::int8},       {"uchar", Type::uint8},
    {"uint8", Type::uint8},    {"short", Type::int16},     {"int16", Type::int16},
    {"ushort", Type::uint16},  {"uint16", Type::uint16},   {"int", Type::int32},
    {"int32", Type::int32},    {"uint", Type::uint32},     {"uint32", Type::uint32},
    {"float", Type::float32},  {"float32", Type::float32}, {"double", Type::float64},
    {"float64", Type::float64}};

constexpr size_t size_of(Type t) {
    constexpr size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[static_cast<int>(t)];
}
constexpr bool is_integer(Type t) { return t < Type::float32; }

struct Property {
    std::string name;
    Type type = Type::float32; // the items' type, for a list
    bool is_list = false;
    Type count_type = Type::uint8;
};

struct Element {
    std::string name;
    uint64_t count = 0;
    std::vector<Property> properties;
    bool has_list() const {
        return std::any_of(properties.begin(), properties.end(),
                           [](const Property& p) { return p.is_list; });
    }
};

struct Header {
    Format format = Format::ascii;
    std::vector<Element> elements;
    size_t data_begin = 0; // the first byte after the end_header line
};

// ---- reading the file ----

std::string cannot_open(const std::string& path) { return "cannot open PLY file '" + path + "'"; }

std::vector<char> read_gzip(const std::string& path) {
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) throw Error(cannot_open(path));
    gzbuffer(f, 1 << 17);
    std::vector<char> bytes;
    constexpr size_t kChunk = 1 << 20;
    for (;;) {
        const size_t old = bytes.size();
        bytes.resize(old + kChunk);
        const int n = gzread(f, bytes.data() + old, static_cast<unsigned>(kChunk));
        bytes.resize(old + std::max(n, 0));
        if (n <= 0) break;
    }
    int status = Z_OK;
    const std::string message = gzerror(f, &status);
    gzclose(f);
    if (status != Z_OK) throw Error(path + ": cannot decompress: " + message);
    return bytes;
}

std::vector<char> read_bytes(const std::string& path) {
    if (path.ends_with(".gz")) return read_gzip(path);
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(path, ec); // fails on directories too
    std::FILE* f = ec ? nullptr : std::fopen(path.c_str(), "rb");
    if (!f) throw Error(cannot_open(path));
    std::vector<char> bytes(size);
    const size_t n = std::fread(bytes.data(), 1, size, f);
    std::fclose(f);
    if (n != size) throw Error(path + ": cannot read the file");
    return bytes;
}

// ---- the header ----

struct Token {
    std::string_view text;
    int column;
};

std::vector<Token> split(std::string_view line) {
    std::vector<Token> tokens;
    size_t i = 0;
    while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\t') {
            ++i;
            continue;
        }
        const size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return tokens;
}

class HeaderParser {
  public:
    HeaderParser(const std::string& path) : path_(path) {}

    Header parse(std::string_view bytes) {
        size_t pos = 0;
        while (pos < bytes.size()) {
            const char* begin = bytes.data() + pos;
            const char* eol =
                static_cast<const char*>(std::memchr(begin, '\n', bytes.size() - pos));
            std::string_view line(begin, eol ? eol - begin : bytes.data() + bytes.size() - begin);
            pos += line.size() + 1;
            if (line.ends_with('\r')) line.remove_suffix(1);
            ++line_;
            if (parse_line(split(line))) {
                header_.data_begin = std::min(pos, bytes.size());
                return header_;
            }
        }
        fail(1, "the header has no end_header line");
    }

  private:
    [[noreturn]] void fail(int column, const std::string& message) const {
        throw Error(path_, line_, column, message);
    }

    // True at end_header.
    bool parse_line(const std::vector<Token>& t) {
        if (line_ == 1) {
            if (t.size() != 1 || t[0].text != "ply") fail(1, "not a PLY file (no 'ply' line)");
            return false;
        }
        if (t.empty()) return false;
        const std::string_view keyword = t[0].text;
        if (keyword == "comment" || keyword == "obj_info") return false;
        if (keyword == "format") {
            format(t);
        } else if (keyword == "element") {
            element(t);
        } else if (keyword == "property") {
            property(t);
        } else if (keyword == "end_header") {
            if (!has_format_) fail(1, "end_header before any format line");
            return true;
        } else {
            fail(t[0].column, "expected format, element, property, comment, obj_info or "
                              "end_header, found '" +
                                  std::string(keyword) + "'");
        }
        return false;
    }

    void format(const std::vector<Token>& t) {
        if (t.size() != 3) fail(1, "expected 'format <encoding> 1.0'");
        if (t[1].text == "ascii")
            header_.format = Format::ascii;
        else if (t[1].text == "binary_little_endian")
            header_.format = Format::binary_little_endian;
        else if (t[1].text == "binary_big_endian")
            header_.format = Format::binary_big_endian;
        else
            fail(t[1].column, "expected ascii, binary_little_endian or binary_big_endian, found '" +
                                  std::string(t[1].text) + "'");
        if (t[2].text != "1.0") fail(t[2].column, "expected version 1.0");
        has_format_ = true;
    }

    void element(const std::vector<Token>& t) {
        if (!has_format_) fail(1, "element before the format line");
        if (t.size() != 3) fail(1, "expected 'element <name> <count>'");
        Element e{std::string(t[1].text), 0, {}};
        const auto [end, ec] = std::from_chars(t[2].text.begin(), t[2].text.end(), e.count);
        if (ec != std::errc() || end != t[2].text.end())
            fail(t[2].column, "expected an element count, found '" + std::string(t[2].text) + "'");
        for (const Element& other : header_.elements)
            if (other.name == e.name) fail(t[1].column, "a second element '" + e.name + "'");
        header_.elements.push_back(std::move(e));
    }

    void property(const std::vector<Token>& t) {
        if (header_.elements.empty()) fail(1, "property before any element");
        Property p;
        if (t.size() == 5 && t[1].text == "list") {
            p = {std::string(t[4].text), type(t[3]), true, type(t[2])};
            if (!is_integer(p.count_type)) fail(t[2].column, "a list's count must be an integer");
        } else if (t.size() == 3) {
            p = {std::string(t[2].text), type(t[1]), false, Type::uint8};
        } else {
            fail(1, "expected 'property <type> <name>' or 'property list <count type> <type> "
                    "<name>'");
        }
        header_.elements.back().properties.push_back(std::move(p));
    }

    Type type(const Token& t) const {
        for (const TypeName& n : kTypeNames)
            if (n.name == t.text) return n.type;
        fail(t.column, "unknown type '" + std::string(t.text) + "'");
    }

    const std::string& path_;
    Header header_;
    bool has_format_ = false;
    int line_ = 0;
};

// ---- which properties make the mesh ----

constexpr int kNoSlot = -1;
// Where each vertex property goes: 0–2 position, 3–5 normal, 6–7 uv, or kNoSlot (skipped).
struct MeshLayout {
    size_t vertex = 0, face = 0; // indices of the two elements in the header
    std::vector<int> vertex_slots;
    bool normals = false, uvs = false;
    size_t face_list = 0; // the index of vertex_indices among the face's properties
};

int find(const Element& e, std::string_view name) {
    for (size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].name == name) return static_cast<int>(i);
    return kNoSlot;
}

size_t find_element(const std::string& path, const Header& h, std::string_view name) {
    for (size_t i = 0; i < h.elements.size(); ++i)
        if (h.elements[i].name == name) return i;
    throw Error(path + ": the header has no '" + std::string(name) + "' element");
}

// Puts the vertex properties `names` in slots first_slot …; false if any is absent.
bool assign(const std::string& path, const Element& e, std::initializer_list<const char*> names,
            int first_slot, MeshLayout& layout) {
    std::vector<int> found;
    for (const char* name : names)
        if (const int i = find(e, name); i != kNoSlot) found.push_back(i);
    if (found.size() < names.size()) return false;
    for (size_t k = 0; k < found.size(); ++k) {
        if (e.properties[found[k]].is_list)
            throw Error(path + ": vertex property '" + e.properties[found[k]].name +
                        "' must be a scalar, not a list");
        layout.vertex_slots[found[k]] = first_slot + static_cast<int>(k);
    }
    return true;
}

MeshLayout mesh_layout(const std::string& path, const Header& h) {
    MeshLayout layout;
    layout.vertex = find_element(path, h, "vertex");
    layout.face = find_element(path, h, "face");
    const Element& vertex = h.elements[layout.vertex];
    layout.vertex_slots.assign(vertex.properties.size(), kNoSlot);
    if (!assign(path, vertex, {"x", "y", "z"}, 0, layout))
        throw Error(path + ": the vertex element needs properties x, y and z");
    layout.normals = assign(path, vertex, {"nx", "ny", "nz"}, 3, layout);
    if (!layout.normals && (find(vertex, "nx") != kNoSlot || find(vertex, "ny") != kNoSlot ||
                            find(vertex, "nz") != kNoSlot))
        throw Error(path + ": vertex normals need all three of nx, ny and nz");
    constexpr std::pair<const char*, const char*> kUvNames[] = {
        {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
    for (const auto& [u, v] : kUvNames)
        if ((layout.uvs = assign(path, vertex, {u, v}, 6, layout))) break;

    const Element& face = h.elements[layout.face];
    int list = find(face, "vertex_indices");
    if (list == kNoSlot) list = find(face, "vertex_index");
    if (list == kNoSlot || !face.properties[list].is_list ||
        !is_integer(face.properties[list].type))
        throw Error(path + ": the face element needs an integer list property vertex_indices");
    layout.face_list = static_cast<size_t>(list);
    return layout;
}

// ---- the data ----

// Thrown by the inputs and the record readers; for_each_record adds the file and the record.
struct DataError {
    std::string what;
};

template <class T, bool Swap>
T load(const char* p) {
    char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if constexpr (Swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

// Reads the value at p, of type t, as a V (double or int64_t: every PLY value fits in either).
template <class V, bool Swap>
V load_as(const char* p, Type t) {
    switch (t) {
    case Type::int8:
        return static_cast<V>(load<int8_t, Swap>(p));
    case Type::uint8:
        return static_cast<V>(load<uint8_t, Swap>(p));
    case Type::int16:
        return static_cast<V>(load<int16_t, Swap>(p));
    case Type::uint16:
        return static_cast<V>(load<uint16_t, Swap>(p));
    case Type::int32:
        return static_cast<V>(load<int32_t, Swap>(p));
    case Type::uint32:
        return static_cast<V>(load<uint32_t, Swap>(p));
    case Type::float32:
        return static_cast<V>(load<float, Swap>(p));
    case Type::float64:
        return static_cast<V>(load<double, Swap>(p));
    }
    return V(0);
}

const DataError kEnded{"the data ends here"};

// Binary data, byte-swapped when the file's byte order is not the machine's.
template <bool Swap>
class BinaryInput {
  public:
    static constexpr bool kBinary = true;
    BinaryInput(const char* p, const char* end) : p_(p), end_(end) {}

    double real(Type t) { return load_as<double, Swap>(take(size_of(t)), t); }
    int64_t integer(Type t) { return load_as<int64_t, Swap>(take(size_of(t)), t); }
    void skip(Type t, uint64_t n = 1) {
        if (n > remaining() / size_of(t)) throw kEnded;
        p_ += n * size_of(t);
    }
    const char* take(size_t n) {
        if (n > remaining()) throw kEnded;
        const char* p = p_;
        p_ += n;
        return p;
    }
    size_t remaining() const { return static_cast<size_t>(end_ - p_); }
    bool at_end() { return p_ == end_; }

  private:
    const char* p_;
    const char* end_;
};

// ASCII data: values separated by any whitespace (records are usually, not necessarily, lines).
class AsciiInput {
  public:
    static constexpr bool kBinary = false;
    AsciiInput(const char* p, const char* end) : p_(p), end_(end) {}

    double real(Type) { return number<double>("a number"); }
    int64_t integer(Type) { return number<int64_t>("an integer"); }
    void skip(Type, uint64_t n = 1) {
        for (uint64_t i = 0; i < n; ++i) token();
    }
    size_t remaining() const { return static_cast<size_t>(end_ - p_); }
    bool at_end() {
        skip_space();
        return p_ == end_;
    }

  private:
    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
    void skip_space() {
        while (p_ != end_ && is_space(*p_)) ++p_;
    }
    std::string_view token() {
        skip_space();
        if (p_ == end_) throw kEnded;
        const char* start = p_;
        while (p_ != end_ && !is_space(*p_)) ++p_;
        return {start, static_cast<size_t>(p_ - start)};
    }
    template <class V>
    V number(const char* expected) {
        const std::string_view t = token();
        V v{};
        const auto [end, ec] = std::from_chars(t.begin(), t.end(), v);
        if (ec != std::errc() || end != t.end())
            throw DataError{"expected " + std::string(expected) + ", found '" + std::string(t) +
                            "'"};
        return v;
    }
    const char* p_;
    const char* end_;
};

// Runs read(i) for every record i of e; a DataError becomes a lumis::Error naming the record.
template <class Read>
void for_each_record(const std::string& path, const Element& e, Read&& read) {
    uint64_t i = 0;
    try {
        for (; i < e.count; ++i) read(i);
    } catch (const DataError& d) {
        throw Error(path + ": " + e.name + " " + std::to_string(i) + " (of " +
                    std::to_string(e.count) + "): " + d.what);
    }
}

template <class In>
void skip_property(In& in, const Property& p) {
    if (!p.is_list) return in.skip(p.type);
    const int64_t n = in.integer(p.count_type);
    if (n < 0) throw DataError{"a list of negative length " + std::to_string(n)};
    in.skip(p.type, static_cast<uint64_t>(n));
}

// A header count the data cannot hold is an error before anything is allocated: a binary record
// takes at least its scalars' and list counts' bytes, an ASCII one two characters per value.
template <class In>
void check_count(const std::string& path, const Element& e, const In& in) {
    size_t least = 0;
    for (const Property& p : e.properties)
        least += !In::kBinary ? 2 : size_of(p.is_list ? p.count_type : p.type);
    const size_t room = in.remaining() + (In::kBinary ? 0 : 1); // the last value needs no space
    if (least > 0 && e.count > room / least)
        throw Error(path + ": the header claims " + std::to_string(e.count) + " " + e.name +
                    " records, but only " + std::to_string(in.remaining()) +
                    " bytes of data are left (each record needs at least " + std::to_string(least) +
                    ")");
}

void add_vertex(const float (&v)[8], const MeshLayout& layout, TriangleMesh& mesh) {
    mesh.positions.emplace_back(v[0], v[1], v[2]);
    if (layout.normals) mesh.normals.emplace_back(v[3], v[4], v[5]);
    if (layout.uvs) mesh.uvs.emplace_back(v[6], v[7]);
}

template <class In>
void read_vertices(const std::string& path, const Element& e, const MeshLayout& layout, In& in,
                   TriangleMesh& mesh) {
    mesh.positions.reserve(e.count);
    if (layout.normals) mesh.normals.reserve(e.count);
    if (layout.uvs) mesh.uvs.reserve(e.count);
    float v[8] = {};
    for_each_record(path, e, [&](uint64_t) {
        for (size_t k = 0; k < e.properties.size(); ++k) {
            const int slot = layout.vertex_slots[k];
            if (slot == kNoSlot)
                skip_property(in, e.properties[k]);
            else
                v[slot] = static_cast<float>(in.real(e.properties[k].type));
        }
        add_vertex(v, layout, mesh);
    });
}

// The fast path of binary vertices without lists: each record has the same size, so each wanted
// property is read at its offset (check_count has made sure all records are there).
template <bool Swap>
void read_fixed_vertices(const Element& e, const MeshLayout& layout, BinaryInput<Swap>& in,
                         TriangleMesh& mesh) {
    struct Field {
        size_t offset;
        Type type;
        int slot;
    };
    std::vector<Field> fields;
    size_t stride = 0;
    for (size_t k = 0; k < e.properties.size(); ++k) {
        if (layout.vertex_slots[k] != kNoSlot)
            fields.push_back({stride, e.properties[k].type, layout.vertex_slots[k]});
        stride += size_of(e.properties[k].type);
    }
    const char* data = in.take(e.count * stride);
    mesh.positions.reserve(e.count);
    if (layout.normals) mesh.normals.reserve(e.count);
    if (layout.uvs) mesh.uvs.reserve(e.count);
    float v[8] = {};
    for (const char* record = data; record != data + e.count * stride; record += stride) {
        for (const Field& f : fields)
            v[f.slot] = static_cast<float>(load_as<double, Swap>(record + f.offset, f.type));
        add_vertex(v, layout, mesh);
    }
}

// Checks one index of a face and returns it.
uint32_t checked_index(int64_t index, uint64_t vertex_count) {
    if (index < 0 || static_cast<uint64_t>(index) >= vertex_count)
        throw DataError{"vertex index " + std::to_string(index) +
                        " is out of range (the file has " + std::to_string(vertex_count) +
                        " vertices)"};
    return static_cast<uint32_t>(index);
}

// Appends the fan (0, i, i + 1) of a face of n vertices, index(j) giving its j-th index; the
// first triangle of a quad's fan goes to `quads` when it is given.
template <class Index>
void add_face(int64_t n, Index&& index, std::vector<uint32_t>& indices,
              std::vector<uint32_t>* quads) {
    if (n < 3)
        throw DataError{"a face needs at least 3 vertices, this one has " + std::to_string(n)};
    if (quads && n == 4) quads->push_back(uint32_t(indices.size() / 3));
    const uint32_t first = index();
    uint32_t previous = index();
    for (int64_t j = 2; j < n; ++j) {
        const uint32_t next = index();
        indices.insert(indices.end(), {first, previous, next});
        previous = next;
    }
}

template <class In>
void read_faces(const std::string& path, const Element& e, const MeshLayout& layout,
                uint64_t vertex_count, In& in, TriangleMesh& mesh, std::vector<uint32_t>* quads) {
    mesh.indices.reserve(3 * e.count);
    const Property& list = e.properties[layout.face_list];
    for_each_record(path, e, [&](uint64_t) {
        for (size_t k = 0; k < e.properties.size(); ++k) {
            if (k != layout.face_list) {
                skip_property(in, e.properties[k]);
                continue;
            }
            add_face(
                in.integer(list.count_type),
                [&] { return checked_index(in.integer(list.type), vertex_count); }, mesh.indices,
                quads);
        }
    });
}

// The fast path of faces that are only `list uchar int|uint vertex_indices`, in machine order.
void read_plain_faces(const std::string& path, const Element& e, uint64_t vertex_count,
                      BinaryInput<false>& in, TriangleMesh& mesh, std::vector<uint32_t>* quads) {
    mesh.indices.reserve(3 * e.count);
    const bool is_signed = e.properties[0].type == Type::int32;
    for_each_record(path, e, [&](uint64_t) {
        const uint8_t n = static_cast<uint8_t>(*in.take(1));
        const char* p = in.take(4 * size_t(n));
        const auto index = [&] {
            const int64_t i =
                is_signed ? int64_t(load<int32_t, false>(p)) : int64_t(load<uint32_t, false>(p));
            p += 4;
            return checked_index(i, vertex_count);
        };
        add_face(n, index, mesh.indices, quads);
    });
}

bool is_plain_face(const Element& e) {
    if (e.properties.size() != 1) return false;
    const Property& p = e.properties[0];
    return p.count_type == Type::uint8 && (p.type == Type::int32 || p.type == Type::uint32);
}

template <class In>
void read_data(const std::string& path, const Header& h, const MeshLayout& layout, In& in,
               TriangleMesh& mesh, std::vector<uint32_t>* quads) {
    const uint64_t vertex_count = h.elements[layout.vertex].count;
    for (size_t k = 0; k < h.elements.size(); ++k) {
        const Element& e = h.elements[k];
        check_count(path, e, in);
        if (k == layout.vertex) {
            if constexpr (In::kBinary) {
                if (!e.has_list()) {
                    read_fixed_vertices(e, layout, in, mesh);
                    continue;
                }
            }
            read_vertices(path, e, layout, in, mesh);
        } else if (k == layout.face) {
            if constexpr (std::is_same_v<In, BinaryInput<false>>) {
                if (is_plain_face(e)) {
                    read_plain_faces(path, e, vertex_count, in, mesh, quads);
                    continue;
                }
            }
            read_faces(path, e, layout, vertex_count, in, mesh, quads);
        } else if (!e.properties.empty()) { // records of no properties take no bytes
            for_each_record(path, e, [&](uint64_t) {
                for (const Property& p : e.properties) skip_property(in, p);
            });
        }
    }
    if (!in.at_end())
        throw Error(path + ": " + std::to_string(in.remaining()) +
                    " bytes of data after the last element: the header's counts do not match "
                    "the data");
}

} // namespace

TriangleMesh read_ply(const std::string& path, std::vector<uint32_t>* quads) {
    const std::vector<char> bytes = read_bytes(path);
    return read_ply_from_memory({bytes.data(), bytes.size()}, path, quads);
}

TriangleMesh read_ply_from_memory(std::string_view bytes, const std::string& path,
                                  std::vector<uint32_t>* quads) {
    const Header header = HeaderParser(path).parse(bytes);
    const MeshLayout layout = mesh_layout(path, header);
    const char* begin = bytes.data() + header.data_begin;
    const char* end = bytes.data() + bytes.size();
    constexpr bool little = std::endian::native == std::endian::little;
    TriangleMesh mesh;
    if (header.format == Format::ascii) {
        AsciiInput in(begin, end);
        read_data(path, header, layout, in, mesh, quads);
    } else if ((header.format == Format::binary_little_endian) == little) {
        BinaryInput<false> in(begin, end);
        read_data(path, header, layout, in, mesh, quads);
    } else {
        BinaryInput<true> in(begin, end);
        read_data(path, header, layout, in, mesh, quads);
    }
    return mesh;
}

} // namespace lumis
