// fit_rgb_table N OUTPUT: runs lumis' RGB → spectrum fit (math/rgb_to_spectrum_table.h) for an
// N³ table per largest component and writes it to OUTPUT. The build runs it once
// (CMakeLists.txt); RgbToSpectrumTable::srgb() reads the file.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "lumis/math/error.h"
#include "lumis/math/rgb_to_spectrum_table.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: fit_rgb_table N OUTPUT\n");
        return 2;
    }
    try {
        const auto start = std::chrono::steady_clock::now();
        const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
        const auto table = lumis::RgbToSpectrumTable::fit(std::stoi(argv[1]), threads);
        table.write(argv[2]);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        std::printf("fit_rgb_table: %d³ × 3 colours in %.1f s on %d threads\n", table.resolution(),
                    took.count(), threads);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fit_rgb_table: error: %s\n", e.what());
        return 2;
    }
}
