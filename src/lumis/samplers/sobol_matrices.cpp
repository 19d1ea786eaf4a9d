// The Sobol' generator matrices from Boost.Random's Joe–Kuo table; see sobol_matrices.h.
#include "lumis/samplers/sobol_matrices.h"

#include <bit>
#include <memory>

#include <boost/random/detail/sobol_table.hpp>

namespace lumis {

namespace {

using JoeKuoTable = boost::random::detail::qrng_tables::sobol;
static_assert(kSobolDimensions <= int(JoeKuoTable::max_dimension),
              "Boost's table has fewer dimensions than lumis asks for");

// Boost stores polynomial j (of dimension j + 1) as the integer whose bit i is the coefficient
// of x^i, leading and constant terms included (x^3 + x + 1 is 0b1011 = 11), and its initial
// numbers m_1 … m_s as minit(j, 0 … s−1).
std::array<uint32_t, kSobolBits> joe_kuo_columns(int dimension) {
    std::array<uint64_t, kSobolBits + 1> m{}; // m[1 … 32]; m_k < 2^k
    if (dimension == 0) {
        m.fill(1);
    } else {
        const uint32_t poly = JoeKuoTable::polynomial(size_t(dimension - 1));
        const int s = std::bit_width(poly) - 1; // the degree
        for (int k = 1; k <= s && k <= kSobolBits; ++k)
            m[k] = JoeKuoTable::minit(size_t(dimension - 1), size_t(k - 1));
        for (int k = s + 1; k <= kSobolBits; ++k) {
            m[k] = m[k - s] ^ (m[k - s] << s);
            // a_j, the coefficient of x^(s−j), is bit s − j of the polynomial.
            for (int j = 1; j < s; ++j)
                if ((poly >> (s - j)) & 1u) m[k] ^= m[k - j] << j;
        }
    }
    std::array<uint32_t, kSobolBits> columns{};
    for (int k = 1; k <= kSobolBits; ++k) columns[k - 1] = uint32_t(m[k] << (kSobolBits - k));
    return columns;
}

std::unique_ptr<SobolMatrices> build_sobol_matrices() {
    auto matrices = std::make_unique<SobolMatrices>();
    for (int d = 0; d < kSobolDimensions; ++d) matrices->columns[d] = joe_kuo_columns(d);
    for (int d = 0; d < kSobolByteTableDimensions; ++d)
        for (uint32_t j = 0; j < 4; ++j)
            for (uint32_t b = 0; b < 256; ++b) {
                const uint32_t v = gf2_product(matrices->columns[d], b << (8 * j));
                matrices->bytes[d][j][b] = v;
                matrices->reversed_bytes[d][j][b] = reverse_bits32(v);
            }
    return matrices;
}

} // namespace

const SobolMatrices& sobol_matrices() {
    static const std::unique_ptr<SobolMatrices> matrices = build_sobol_matrices();
    return *matrices;
}

} // namespace lumis
