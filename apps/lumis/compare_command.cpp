// `lumis compare A B`: error metrics of image A against reference B.
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "commands.h"
#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "lumis/math/error.h"

namespace lumis::cli {

namespace {
struct CompareArgs {
    std::string test, reference;
    bool json = false;
    int downsample = 1;
};

int run_compare(const CompareArgs& a) {
    if (a.downsample < 1) throw lumis::Error("--downsample must be >= 1");
    Image test = read_image(a.test), ref = read_image(a.reference);
    // A reference rendered at k times the size is box-averaged to the test's size first.
    const int k = ref.width() / std::max(test.width(), 1);
    if (k > 1 && ref.width() == k * test.width() && ref.height() == k * test.height()) {
        if (!a.json)
            fmt::print("reference {}x{} box-averaged {}x{} to the test's size\n", ref.width(),
                       ref.height(), k, k);
        ref = box_downsample(ref, k);
    }
    if (a.downsample > 1) {
        test = box_downsample(test, a.downsample);
        ref = box_downsample(ref, a.downsample);
    }
    const ImageMetrics m = compare_images(test, ref);
    if (a.json)
        fmt::print("{}\n", metrics_json(m).dump(2));
    else
        fmt::print("{} against {} ({}x{})\n{}", a.test, a.reference, m.width, m.height,
                   format_metrics_table(m));
    return 0;
}
} // namespace

Run add_compare_command(CLI::App& app) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "error of image A against reference B: MSE, relative MSE, RMSE, MAE");
    cmd->add_option("A", args->test, "the image to judge (.exr, .pfm, .png)")->required();
    cmd->add_option("B", args->reference, "the reference image")->required();
    cmd->add_flag("--json", args->json, "print the metrics as JSON");
    cmd->add_option("--downsample", args->downsample,
                    "box-average NxN blocks of both images first (as for a noisy reference)")
        ->capture_default_str();
    return [cmd, args]() -> int { return *cmd ? run_compare(*args) : -1; };
}

} // namespace lumis::cli
