#include "study_reference.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lumis/image/atomic_write.h"
#include "lumis/image/exr_io.h"
#include "lumis/image/image_io.h"
#include "lumis/math/error.h"
#include "lumis/render/progress.h"
#include "render_setup.h"

namespace lumis::cli {

namespace fs = std::filesystem;

namespace {

// Mean over pixels and channels of var / (r² + 0.01): the expected relMSE of `mean` (the
// definition of image/metrics.h with the squared error replaced by its expectation).
double estimated_rel_mse(const Image& mean, const Image& variance) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < mean.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double r = mean.pixels()[i][c], v = variance.pixels()[i][c];
            if (!std::isfinite(r) || !std::isfinite(v)) continue;
            sum += v / (r * r + 1e-2);
            ++n;
        }
    return n ? sum / double(n) : 0.0;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A file named with its size and modification time, so that a changed file changes a key.
std::string file_identity(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return path;
    return fmt::format("{} ({} bytes, modified {})", path, fs::file_size(path, ec),
                       fs::last_write_time(path, ec).time_since_epoch().count());
}

// What the cached reference depends on: the scene (a file by its size and time too), the
// resolution, the options, the count and the seed.
std::string reference_key(const StudyPlan& plan, const std::vector<std::string>& options, int spp) {
    const std::string scene = file_identity(plan.spec.scene);
    return fmt::format("lumis study reference 1\nscene {}\nresolution {}x{}\noptions {}\nspp "
                       "{}\nseed {}\n",
                       scene, plan.width, plan.height, fmt::join(options, " "), spp,
                       kReferenceSeed);
}

std::string extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext;
}

// The given image, copied into the study directory (with its variance layer, if it has one)
// so that the directory holds everything its page shows.
StudyReference given_reference(const StudyPlan& plan, const std::string& dir) {
    StudyReference ref;
    ref.source = "given";
    const std::string& path = plan.spec.reference;
    ref.key = "given " + file_identity(path);
    const Image image = read_given_reference(plan);
    std::vector<NamedLayer> layers;
    if (extension(path) == ".exr")
        for (NamedLayer& l : read_exr_layers(path))
            if (l.name == "variance") layers.push_back(std::move(l));
    ref.exr = "reference.exr";
    ref.png = "reference.png";
    write_image((fs::path(dir) / ref.exr).string(), image, layers);
    write_image((fs::path(dir) / ref.png).string(), image, {}, plan.spec.exposure);
    fs::remove(fs::path(dir) / "reference.key"); // what is there is no cached render
    return ref;
}

// The reference as read back from DIR/reference.exr, with its own estimated relMSE.
void read_back(const std::string& dir, StudyReference& ref) {
    const std::string exr = (fs::path(dir) / ref.exr).string();
    ref.image = read_exr(exr);
    for (const NamedLayer& l : read_exr_layers(exr))
        if (l.name == "variance") ref.rel_mse_estimate = estimated_rel_mse(ref.image, l.image);
}

} // namespace

Image read_given_reference(const StudyPlan& plan) {
    const std::string& path = plan.spec.reference;
    const std::string ext = extension(path);
    if (ext != ".exr" && ext != ".pfm")
        throw Error(fmt::format("--reference {}: expected an .exr or .pfm file", path));
    Image image = read_image(path);
    if (image.width() != plan.width || image.height() != plan.height)
        throw Error(fmt::format("--reference {} is {}x{}, the study renders {}x{}", path,
                                image.width(), image.height(), plan.width, plan.height));
    return image;
}

int default_reference_spp(const std::vector<int>& spp) {
    return std::clamp(8 * spp.back(), 1024, 4096);
}

std::optional<StudyReference> prepare_reference(const StudyPlan& plan, const std::string& dir) {
    if (!plan.spec.reference.empty()) {
        StudyReference ref = given_reference(plan, dir);
        read_back(dir, ref);
        return ref;
    }
    StudyReference ref;
    ref.source = "rendered";
    ref.options = plan.reference_options;
    ref.spp =
        plan.spec.reference_spp > 0 ? plan.spec.reference_spp : default_reference_spp(plan.spp);
    ref.exr = "reference.exr";
    ref.png = "reference.png";
    const fs::path exr = fs::path(dir) / ref.exr, key_file = fs::path(dir) / "reference.key";
    const std::string key = reference_key(plan, ref.options, ref.spp);
    ref.key = key;
    const bool cached = fs::exists(exr) && fs::exists(key_file) && read_text(key_file) == key;
    if (!cached) {
        RenderSetup s = parse_render_setup(plan.spec, ref.options, "the reference");
        s.spp = ref.spp;
        s.seed = kReferenceSeed;
        const auto scene = load_scene(s);
        const auto integrator = make_integrator(s);
        const auto sampler = make_sampler(s);
        RenderOptions options = render_options(s);
        options.progress = !plan.spec.quiet && stderr_is_terminal();
        if (!plan.spec.quiet)
            fmt::print(stderr, "reference: {} spp of {}\n", ref.spp, integrator->describe());
        Film film(plan.width, plan.height);
        const RenderStats stats = render(*scene, *integrator, *sampler, film, options);
        if (stats.interrupted) return std::nullopt;
        write_film(exr.string(), film, plan.spec.exposure);
        write_image((fs::path(dir) / ref.png).string(), film.mean(), {}, plan.spec.exposure);
        write_file_atomically(key_file.string(),
                              [&](const std::string& tmp) { std::ofstream(tmp) << key; });
    }
    read_back(dir, ref);
    return ref;
}

} // namespace lumis::cli
