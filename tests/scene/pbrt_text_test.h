// A test fixture for the pbrt-v4 reader: scene text written to a file of the test's own
// directory and loaded, or the message of the error loading it gives.
#pragma once

#include <fstream>
#include <memory>
#include <string>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "support/temp_dir.h"

namespace lumis::pbrt {

class PbrtTextTest : public testing_support::TempDirTest {
  protected:
    void write(const std::string& name, const std::string& text) {
        std::ofstream(file(name)) << text;
    }
    // Writes `text` to `name` in the test's directory and loads it.
    std::unique_ptr<Scene> load(const std::string& text, const std::string& name = "scene.pbrt") {
        write(name, text);
        return load_pbrt_scene(file(name), {}, settings);
    }
    // The message of the lumis::Error that loading `text` throws ("" if none).
    std::string error_of(const std::string& text) {
        try {
            load(text);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    }
    SceneFileSettings settings;
};

} // namespace lumis::pbrt
