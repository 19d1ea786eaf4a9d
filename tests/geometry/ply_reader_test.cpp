// The PLY reader reads back exactly what a small writer here puts in a file, in every encoding
// (ASCII, binary little- and big-endian, each plain and gzipped), with and without normals and
// uvs, across every scalar type and with properties and elements it must skip; and every
// malformed file gives a lumis::Error naming the file, never a crash or an allocation failure.
// The values are exact in float, so every comparison is exact.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "lumis/geometry/ply_reader.h"
#include "lumis/math/error.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

enum class Encoding { ascii, little, big };

struct PlyProperty {
    std::string type;
    std::string name;
    std::string count_type = {}; // empty: a scalar; else a list with this count type
};

// An element's records are flat lists of values: a list property takes its count, then its items.
struct PlyElement {
    std::string name;
    std::vector<PlyProperty> properties;
    std::vector<std::vector<double>> records;
};

// Appends v as a binary value of the PLY type `type`.
void put_binary(const std::string& type, double v, bool big, std::string& out) {
    char b[8];
    size_t n = 0;
    const auto as = [&](auto x) {
        n = sizeof(x);
        std::memcpy(b, &x, n);
    };
    if (type == "char" || type == "int8")
        as(static_cast<int8_t>(v));
    else if (type == "uchar" || type == "uint8")
        as(static_cast<uint8_t>(v));
    else if (type == "short" || type == "int16")
        as(static_cast<int16_t>(v));
    else if (type == "ushort" || type == "uint16")
        as(static_cast<uint16_t>(v));
    else if (type == "int" || type == "int32")
        as(static_cast<int32_t>(v));
    else if (type == "uint" || type == "uint32")
        as(static_cast<uint32_t>(v));
    else if (type == "float" || type == "float32")
        as(static_cast<float>(v));
    else if (type == "double" || type == "float64")
        as(v);
    else
        ADD_FAILURE() << "test writer: unknown type " << type;
    if (big == (std::endian::native == std::endian::little)) std::reverse(b, b + n);
    out.append(b, n);
}

void put(const std::string& type, double v, Encoding enc, std::string& out) {
    if (enc != Encoding::ascii) return put_binary(type, v, enc == Encoding::big, out);
    char text[32];
    std::snprintf(text, sizeof text, "%.17g ", v);
    out += text;
}

std::string ply_header(Encoding enc, const std::vector<PlyElement>& elements) {
    const char* formats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
    std::string h = "ply\nformat " + std::string(formats[int(enc)]) + " 1.0\n";
    h += "comment written by ply_reader_test\nobj_info not a mesh property\n";
    for (const PlyElement& e : elements) {
        h += "element " + e.name + " " + std::to_string(e.records.size()) + "\n";
        for (const PlyProperty& p : e.properties)
            h += p.count_type.empty()
                     ? "property " + p.type + " " + p.name + "\n"
                     : "property list " + p.count_type + " " + p.type + " " + p.name + "\n";
    }
    return h + "end_header\n";
}

std::string ply_bytes(Encoding enc, const std::vector<PlyElement>& elements) {
    std::string out = ply_header(enc, elements);
    for (const PlyElement& e : elements) {
        for (const std::vector<double>& r : e.records) {
            size_t i = 0;
            for (const PlyProperty& p : e.properties) {
                if (p.count_type.empty()) {
                    put(p.type, r.at(i++), enc, out);
                    continue;
                }
                const size_t n = static_cast<size_t>(r.at(i));
                put(p.count_type, r.at(i++), enc, out);
                for (size_t k = 0; k < n; ++k) put(p.type, r.at(i++), enc, out);
            }
            if (enc == Encoding::ascii) out += "\n";
        }
    }
    return out;
}

void write_file(const std::string& path, const std::string& bytes) {
    if (path.ends_with(".gz")) {
        gzFile f = gzopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        ASSERT_EQ(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())),
                  static_cast<int>(bytes.size()));
        gzclose(f);
        return;
    }
    std::ofstream(path, std::ios::binary) << bytes;
}

// The test mesh: 6 vertices, a triangle, a quad and a pentagon.
constexpr int kVertices = 6;
Vec3 position(int i) { return {0.5f * i, -1.25f * i, i + 0.75f}; }
Vec3 normal(int i) { return {0.25f * i, 1, -0.5f}; }
Vec2 uv(int i) { return {i / 8.0f, 1 - i / 4.0f}; }
const std::vector<std::vector<double>> kFaces = {{3, 0, 1, 2}, {4, 2, 1, 3, 4}, {5, 0, 2, 4, 5, 1}};
// The triangle, the quad split as (0 1 2), (0 2 3), the pentagon as the fan from its first vertex.
const std::vector<uint32_t> kTriangles = {0, 1, 2, 2, 1, 3, 2, 3, 4, 0, 2, 4, 0, 4, 5, 0, 5, 1};

std::vector<PlyElement> mesh_elements(bool normals, bool uvs) {
    PlyElement v{"vertex", {{"float", "x"}, {"float", "y"}, {"float", "z"}}, {}};
    if (normals)
        v.properties.insert(v.properties.end(),
                            {{"float", "nx"}, {"float", "ny"}, {"float", "nz"}});
    if (uvs) v.properties.insert(v.properties.end(), {{"float", "u"}, {"float", "v"}});
    for (int i = 0; i < kVertices; ++i) {
        std::vector<double> r = {position(i).x, position(i).y, position(i).z};
        if (normals) r.insert(r.end(), {normal(i).x, normal(i).y, normal(i).z});
        if (uvs) r.insert(r.end(), {uv(i).x, uv(i).y});
        v.records.push_back(r);
    }
    return {v, {"face", {{"int", "vertex_indices", "uchar"}}, kFaces}};
}

void expect_mesh(const TriangleMesh& m, bool normals, bool uvs) {
    ASSERT_EQ(m.positions.size(), size_t(kVertices));
    ASSERT_EQ(m.normals.size(), normals ? size_t(kVertices) : 0);
    ASSERT_EQ(m.uvs.size(), uvs ? size_t(kVertices) : 0);
    for (int i = 0; i < kVertices; ++i) {
        EXPECT_EQ(m.positions[i].x, position(i).x) << i;
        EXPECT_EQ(m.positions[i].y, position(i).y) << i;
        EXPECT_EQ(m.positions[i].z, position(i).z) << i;
        if (normals) {
            EXPECT_EQ(m.normals[i].x, normal(i).x) << i;
            EXPECT_EQ(m.normals[i].y, normal(i).y) << i;
            EXPECT_EQ(m.normals[i].z, normal(i).z) << i;
        }
        if (uvs) {
            EXPECT_EQ(m.uvs[i].x, uv(i).x) << i;
            EXPECT_EQ(m.uvs[i].y, uv(i).y) << i;
        }
    }
    EXPECT_EQ(m.indices, kTriangles);
}

const char* kSuffix[] = {".ply", ".ply.gz"};

class PlyReader : public testing_support::TempDirTest {
  protected:
    std::string write(const std::string& name, const std::string& bytes) {
        const std::string path = file(name);
        write_file(path, bytes);
        return path;
    }
};

// Little-endian files take the reader's fast paths (fixed vertex records, uchar/int faces), the
// big-endian ones its general loops, ASCII its text input: all must agree with the writer.
TEST_F(PlyReader, ReadsTheMeshInEveryEncodingWithAndWithoutNormalsAndUvs) {
    for (Encoding enc : {Encoding::ascii, Encoding::little, Encoding::big})
        for (const char* suffix : kSuffix)
            for (bool normals : {false, true})
                for (bool uvs : {false, true}) {
                    SCOPED_TRACE(testing::Message() << "encoding " << int(enc) << suffix
                                                    << " normals " << normals << " uvs " << uvs);
                    const std::string path = write("mesh" + std::string(suffix),
                                                   ply_bytes(enc, mesh_elements(normals, uvs)));
                    expect_mesh(read_ply(path), normals, uvs);
                }
}

// The in-memory entry point (the fuzz target's) reads the bytes exactly as read_ply reads the
// file, and its errors name the name it is given.
TEST_F(PlyReader, FromMemoryIsTheSameReaderUnderTheGivenName) {
    for (Encoding enc : {Encoding::ascii, Encoding::little, Encoding::big}) {
        SCOPED_TRACE(int(enc));
        expect_mesh(read_ply_from_memory(ply_bytes(enc, mesh_elements(true, true)), "m.ply"), true,
                    true);
    }
    try {
        read_ply_from_memory("ply\nformat ascii 1.0\n", "in-memory.ply");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "in-memory.ply:2:1: the header has no end_header line");
    }
}

TEST_F(PlyReader, SaysWhichTrianglesWereQuadsWhenAsked) {
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 3\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n"
                            "3 0 1 4\n4 0 1 2 3\n5 0 1 2 3 4\n";
    std::vector<uint32_t> quads;
    const TriangleMesh m = read_ply_from_memory(ply, "q.ply", &quads);
    EXPECT_EQ(m.triangle_count(), 6u);          // 1 + 2 + 3: the fans
    EXPECT_EQ(quads, std::vector<uint32_t>{1}); // the quad's fan starts at triangle 1
    EXPECT_EQ(std::vector<uint32_t>(m.indices.begin() + 3, m.indices.begin() + 9),
              (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST_F(PlyReader, TakesEveryNamingOfTheUvPair) {
    for (const auto& [u, v] : std::vector<std::pair<std::string, std::string>>{
             {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}}) {
        SCOPED_TRACE(u);
        std::vector<PlyElement> elements = mesh_elements(false, true);
        elements[0].properties[3].name = u;
        elements[0].properties[4].name = v;
        expect_mesh(read_ply(write("uv.ply", ply_bytes(Encoding::little, elements))), false, true);
    }
}

// Every scalar type and alias, in positions, normals, uvs, counts and indices, with properties
// and elements to skip before, between and after the mesh's own. `vertex_list` adds a list to
// the vertices, which turns off the fixed-record path of binary vertices.
std::vector<PlyElement> elements_with_extras(bool vertex_list) {
    PlyElement v{"vertex",
                 {{"uchar", "red"},
                  {"int16", "x"},
                  {"double", "y"},
                  {"char", "flag"},
                  {"uint8", "z"},
                  {"ushort", "extra16"},
                  {"float32", "nx"},
                  {"float64", "ny"},
                  {"int", "nz"},
                  {"uint", "id"},
                  {"float", "texture_s"},
                  {"int32", "big_extra"},
                  {"double", "texture_t"},
                  {"uint16", "tail"}},
                 {}};
    if (vertex_list) v.properties.insert(v.properties.begin() + 4, {"float", "junk", "uint8"});
    for (int i = 0; i < kVertices; ++i) {
        std::vector<double> r = {200,     -3.0 + i,    0.125 * i, -100, 7.0 * i,
                                 65000,   0.25 * i,    -0.5 * i,  -2,   4000000000.0,
                                 uv(i).x, -2000000000, uv(i).y,   12345};
        if (vertex_list) { // a list of i mod 3 items
            std::vector<double> junk = {double(i % 3)};
            for (int k = 0; k < i % 3; ++k) junk.push_back(1.5 + k);
            r.insert(r.begin() + 4, junk.begin(), junk.end());
        }
        v.records.push_back(r);
    }
    PlyElement edge{"edge",
                    {{"int", "vertex1"}, {"int", "vertex2"}, {"uint32", "crease", "ushort"}},
                    {{0, 1, 2, 7, 8}, {1, 2, 0}, {4, 5, 3, 1, 2, 3}}};
    PlyElement face{"face",
                    {{"uchar", "flags"},
                     {"uint16", "vertex_index", "int32"},
                     {"int", "face_indices"},
                     {"float", "weights", "uint"}},
                    {}};
    for (size_t f = 0; f < kFaces.size(); ++f) {
        std::vector<double> r = {255};
        r.insert(r.end(), kFaces[f].begin(), kFaces[f].end());
        r.insert(r.end(), {double(f), 2, 0.5, 0.25});
        face.records.push_back(r);
    }
    PlyElement material{
        "material", {{"float", "r"}, {"int8", "name", "int16"}}, {{0.5, 2, 65, 66}}};
    return {v, edge, face, material};
}

TEST_F(PlyReader, ConvertsEveryTypeAndSkipsOtherPropertiesAndElements) {
    for (Encoding enc : {Encoding::ascii, Encoding::little, Encoding::big})
        for (bool vertex_list : {false, true}) {
            SCOPED_TRACE(testing::Message() << "encoding " << int(enc) << " list " << vertex_list);
            const TriangleMesh m =
                read_ply(write("extras.ply", ply_bytes(enc, elements_with_extras(vertex_list))));
            ASSERT_EQ(m.positions.size(), size_t(kVertices));
            ASSERT_EQ(m.normals.size(), size_t(kVertices));
            ASSERT_EQ(m.uvs.size(), size_t(kVertices));
            for (int i = 0; i < kVertices; ++i) {
                EXPECT_EQ(m.positions[i].x, -3.0f + i);
                EXPECT_EQ(m.positions[i].y, 0.125f * i);
                EXPECT_EQ(m.positions[i].z, 7.0f * i);
                EXPECT_EQ(m.normals[i].x, 0.25f * i);
                EXPECT_EQ(m.normals[i].y, -0.5f * i);
                EXPECT_EQ(m.normals[i].z, -2.0f);
                EXPECT_EQ(m.uvs[i].x, uv(i).x);
                EXPECT_EQ(m.uvs[i].y, uv(i).y);
            }
            EXPECT_EQ(m.indices, kTriangles);
        }
}

// ---- malformed files ----

// The message of the lumis::Error that reading `path` throws, or "" if it reads. Any other
// exception (std::bad_alloc from a count believed, say) escapes and fails the test.
std::string error_of(const std::string& path) {
    try {
        read_ply(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

#define EXPECT_ERROR(path, part)                                                                   \
    do {                                                                                           \
        const std::string message = error_of(path);                                                \
        EXPECT_NE(message.find(path), std::string::npos) << "message: " << message;                \
        EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;                \
    } while (0)

TEST_F(PlyReader, MissingFile) {
    const std::string path = file("absent.ply");
    EXPECT_EQ(error_of(path), "cannot open PLY file '" + path + "'");
    EXPECT_EQ(error_of(path + ".gz"), "cannot open PLY file '" + path + ".gz'");
    EXPECT_EQ(error_of(dir_.string()), "cannot open PLY file '" + dir_.string() + "'");
}

const std::string kMeshProperties = "element vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\n";

TEST_F(PlyReader, BadHeaders) {
    const std::map<std::string, std::pair<std::string, std::string>> cases = {
        {"not_ply", {"plx\nformat ascii 1.0\n" + kMeshProperties + "end_header\n", ":1:1: not a"}},
        {"format",
         {"ply\nformat binary_middle_endian 1.0\n" + kMeshProperties + "end_header\n",
          ":2:8: expected ascii"}},
        {"version", {"ply\nformat ascii 2.0\n" + kMeshProperties + "end_header\n", "version"}},
        {"no_end", {"ply\nformat ascii 1.0\n" + kMeshProperties, "no end_header"}},
        {"type",
         {"ply\nformat ascii 1.0\nelement vertex 1\nproperty flt x\nend_header\n",
          ":4:10: unknown type 'flt'"}},
        {"orphan",
         {"ply\nformat ascii 1.0\nproperty float x\n" + kMeshProperties + "end_header\n",
          ":3:1: property before any element"}},
        {"keyword", {"ply\nformat ascii 1.0\nelemnt vertex 1\nend_header\n", ":3:1: expected"}},
        {"count",
         {"ply\nformat ascii 1.0\nelement vertex -4\nend_header\n", "expected an element count"}},
        {"no_z",
         {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
          "element face 0\nproperty list uchar int vertex_indices\nend_header\n",
          "x, y and z"}},
        {"no_face",
         {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
          "property float z\nend_header\n",
          "no 'face' element"}},
        {"no_list",
         {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
          "property float z\nelement face 0\nproperty int vertex_indices\nend_header\n",
          "vertex_indices"}},
        {"half_normal",
         {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
          "property float y\nproperty float z\nproperty float nx\nelement face 0\n"
          "property list uchar int vertex_indices\nend_header\n",
          "nx, ny and nz"}},
    };
    for (const auto& [name, c] : cases) {
        SCOPED_TRACE(name);
        EXPECT_ERROR(write(name + ".ply", c.first), c.second);
    }
}

// Data that ends early, in every encoding and in each element: the error names the record.
TEST_F(PlyReader, TruncatedData) {
    for (Encoding enc : {Encoding::ascii, Encoding::little, Encoding::big}) {
        SCOPED_TRACE(int(enc));
        const std::string bytes = ply_bytes(enc, elements_with_extras(true));
        const size_t header = ply_header(enc, elements_with_extras(true)).size();
        EXPECT_ERROR(write("short_face.ply", bytes.substr(0, bytes.size() - 12)), "ends here");
        EXPECT_ERROR(write("short_vertex.ply", bytes.substr(0, header + 30)), "vertex ");
        const std::string plain = ply_bytes(enc, mesh_elements(true, true));
        EXPECT_ERROR(write("short_plain.ply", plain.substr(0, plain.size() - 3)), "face 2 (of 3)");
    }
}

TEST_F(PlyReader, BadFaces) {
    for (Encoding enc : {Encoding::ascii, Encoding::little, Encoding::big})
        for (bool extras : {false, true}) {
            SCOPED_TRACE(testing::Message() << int(enc) << " extras " << extras);
            std::vector<PlyElement> elements =
                extras ? elements_with_extras(false) : mesh_elements(false, false);
            std::vector<double>& face1 = elements[extras ? 2 : 1].records[1];
            const size_t first = extras ? 1 : 0; // where the vertex list starts in the record
            const std::vector<double> kept = face1;
            face1[first + 1] = kVertices; // one past the last vertex
            EXPECT_ERROR(write("range.ply", ply_bytes(enc, elements)), "face 1 (of 3)");
            EXPECT_ERROR(write("range.ply", ply_bytes(enc, elements)), "out of range");
            face1[first + 1] = -1;
            if (!extras) EXPECT_ERROR(write("negative.ply", ply_bytes(enc, elements)), "-1");
            face1 = kept;
            face1[first] = 2; // a 2-gon: drop one index
            face1.erase(face1.begin() + first + 3, face1.begin() + first + 5);
            EXPECT_ERROR(write("two.ply", ply_bytes(enc, elements)), "face 1 (of 3)");
            EXPECT_ERROR(write("two.ply", ply_bytes(enc, elements)), "at least 3");
            // The last vertex and a triangle are fine: the bounds are exactly these.
            face1 = {3, 5, 4, 3};
            if (!extras) {
                EXPECT_NO_THROW(read_ply(write("ok.ply", ply_bytes(enc, elements))));
            }
        }
}

TEST_F(PlyReader, CountsThatDoNotMatchTheData) {
    for (Encoding enc : {Encoding::ascii, Encoding::little, Encoding::big}) {
        SCOPED_TRACE(int(enc));
        std::vector<PlyElement> elements = mesh_elements(false, false);
        std::string bytes = ply_bytes(enc, elements);
        // The header says 2 faces, the data holds 3.
        const std::string header = ply_header(enc, elements);
        std::string fewer = header;
        fewer.replace(fewer.find("element face 3"), 14, "element face 2");
        EXPECT_ERROR(write("more.ply", fewer + bytes.substr(header.size())), "after the last");
        // Absurd counts: errors, not allocations of terabytes.
        std::string absurd = header;
        absurd.replace(absurd.find("element vertex 6"), 16, "element vertex 1000000000000");
        EXPECT_ERROR(write("absurd.ply", absurd + bytes.substr(header.size())), "claims");
        absurd = header;
        absurd.replace(absurd.find("element face 3"), 14, "element face 1000000000000");
        EXPECT_ERROR(write("absurd.ply", absurd + bytes.substr(header.size())), "claims");
    }
    // A list length of 4·10⁹ in a face (big-endian uint 0xEE6B2800): the data ends long before.
    PlyElement v = mesh_elements(false, false)[0];
    PlyElement f{"face", {{"int", "vertex_indices", "uint"}}, {{3, 0, 1, 2}}};
    std::string long_list = ply_bytes(Encoding::big, {v, f});
    long_list.replace(long_list.size() - 16, 4, "\xEE\x6B\x28\x00", 4);
    EXPECT_ERROR(write("long_list.ply", long_list), "face 0 (of 1): the data ends here");
    // An element of no properties takes no bytes, however many records it claims.
    PlyElement empty{"nothing", {}, {}};
    std::string bytes = ply_bytes(
        Encoding::little, {empty, mesh_elements(false, false)[0], mesh_elements(false, false)[1]});
    bytes.replace(bytes.find("element nothing 0"), 17, "element nothing 1000000000000");
    expect_mesh(read_ply(write("nothing.ply", bytes)), false, false);
}

TEST_F(PlyReader, NotANumberAndCorruptGzip) {
    std::string bytes = ply_bytes(Encoding::ascii, mesh_elements(false, false));
    bytes.replace(bytes.find("end_header\n") + 11, 1, "zero");
    EXPECT_ERROR(write("nan.ply", bytes), "vertex 0 (of 6): expected a number, found 'zero");

    const std::string gz = write("mesh.ply.gz", ply_bytes(Encoding::little, mesh_elements(1, 1)));
    std::ifstream in(gz, std::ios::binary);
    const std::string compressed((std::istreambuf_iterator<char>(in)), {});
    EXPECT_ERROR(write("cut.ply.gz", compressed.substr(0, compressed.size() / 2)), "");
    std::string flipped = compressed;
    flipped[flipped.size() / 2] ^= 0x55;
    EXPECT_ERROR(write("flipped.ply.gz", flipped), "");
}

} // namespace
} // namespace lumis
