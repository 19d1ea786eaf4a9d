// A ParserTarget for tests: it writes each call down as one line of text ("translate 1 2 3",
// "shape sphere {float radius [2]}") with the call's location, and keeps every parameter list, so
// that a test can compare what the parser saw with what the file says.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "lumis/scene/pbrt/parser.h"

namespace lumis::pbrt::testing {

// Shortest text that reads back as the same double, so comparisons are exact.
inline std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// {type name [values]} per parameter, in order.
inline std::string params_text(const ParamList& list) {
    std::string s = "{";
    for (const Param& p : list.params()) {
        if (s.size() > 1) s += ", ";
        s += std::string(param_type_name(p.type)) + " " + p.name + " [";
        std::string values;
        const auto add = [&](const std::string& v) { values += (values.empty() ? "" : " ") + v; };
        for (double x : p.numbers) add(number_text(x));
        for (const std::string& x : p.strings) add('"' + x + '"');
        for (uint8_t b : p.bools) add(b ? "true" : "false");
        s += values + "]";
    }
    return s + "}";
}

class Recorder : public ParserTarget {
  public:
    std::vector<std::string> calls;
    std::vector<FileLocation> locations; // one per call but end_of_files
    std::vector<ParamList> lists;        // of the calls that take parameters

    void identity(const FileLocation& l) override { add("identity", l); }
    void translate(double x, double y, double z, const FileLocation& l) override {
        add("translate" + nums({x, y, z}), l);
    }
    void scale(double x, double y, double z, const FileLocation& l) override {
        add("scale" + nums({x, y, z}), l);
    }
    void rotate(double a, double x, double y, double z, const FileLocation& l) override {
        add("rotate" + nums({a, x, y, z}), l);
    }
    void look_at(double ex, double ey, double ez, double lx, double ly, double lz, double ux,
                 double uy, double uz, const FileLocation& l) override {
        add("look_at" + nums({ex, ey, ez, lx, ly, lz, ux, uy, uz}), l);
    }
    void concat_transform(const std::array<double, 16>& m, const FileLocation& l) override {
        add("concat_transform" + nums({m.begin(), m.end()}), l);
    }
    void transform(const std::array<double, 16>& m, const FileLocation& l) override {
        add("transform" + nums({m.begin(), m.end()}), l);
    }
    void coordinate_system(const std::string& n, const FileLocation& l) override {
        add("coordinate_system " + n, l);
    }
    void coord_sys_transform(const std::string& n, const FileLocation& l) override {
        add("coord_sys_transform " + n, l);
    }
    void reverse_orientation(const FileLocation& l) override { add("reverse_orientation", l); }
    void active_transform(const std::string& w, const FileLocation& l) override {
        add("active_transform " + w, l);
    }
    void transform_times(double s, double e, const FileLocation& l) override {
        add("transform_times" + nums({s, e}), l);
    }
    void option(const std::string& n, const std::string& v, const FileLocation& l) override {
        add("option " + n + " = " + v, l);
    }
    void color_space(const std::string& n, const FileLocation& l) override {
        add("color_space " + n, l);
    }
    void camera(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("camera", t, p, l);
    }
    void film(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("film", t, p, l);
    }
    void sampler(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("sampler", t, p, l);
    }
    void pixel_filter(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("pixel_filter", t, p, l);
    }
    void integrator(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("integrator", t, p, l);
    }
    void accelerator(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("accelerator", t, p, l);
    }
    void make_named_medium(const std::string& n, const ParamList& p,
                           const FileLocation& l) override {
        add("make_named_medium", n, p, l);
    }
    void medium_interface(const std::string& in, const std::string& out,
                          const FileLocation& l) override {
        add("medium_interface " + in + " " + out, l);
    }
    void world_begin(const FileLocation& l) override { add("world_begin", l); }
    void attribute_begin(const FileLocation& l) override { add("attribute_begin", l); }
    void attribute_end(const FileLocation& l) override { add("attribute_end", l); }
    void attribute(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("attribute", t, p, l);
    }
    void transform_begin(const FileLocation& l) override { add("transform_begin", l); }
    void transform_end(const FileLocation& l) override { add("transform_end", l); }
    void texture(const std::string& n, const std::string& vt, const std::string& c,
                 const ParamList& p, const FileLocation& l) override {
        add("texture", n + " " + vt + " " + c, p, l);
    }
    void material(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("material", t, p, l);
    }
    void make_named_material(const std::string& n, const ParamList& p,
                             const FileLocation& l) override {
        add("make_named_material", n, p, l);
    }
    void named_material(const std::string& n, const FileLocation& l) override {
        add("named_material " + n, l);
    }
    void light_source(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("light_source", t, p, l);
    }
    void area_light_source(const std::string& t, const ParamList& p,
                           const FileLocation& l) override {
        add("area_light_source", t, p, l);
    }
    void shape(const std::string& t, const ParamList& p, const FileLocation& l) override {
        add("shape", t, p, l);
    }
    void object_begin(const std::string& n, const FileLocation& l) override {
        add("object_begin " + n, l);
    }
    void object_end(const FileLocation& l) override { add("object_end", l); }
    void object_instance(const std::string& n, const FileLocation& l) override {
        add("object_instance " + n, l);
    }
    void end_of_files() override { calls.push_back("end_of_files"); }

  private:
    static std::string nums(const std::vector<double>& v) {
        std::string s;
        for (double x : v) {
            s += ' ';
            s += number_text(x);
        }
        return s;
    }
    void add(const std::string& call, const FileLocation& l) {
        calls.push_back(call);
        locations.push_back(l);
    }
    void add(const std::string& call, const std::string& arg, const ParamList& p,
             const FileLocation& l) {
        add(call + " " + arg + " " + params_text(p), l);
        lists.push_back(p);
    }
};

} // namespace lumis::pbrt::testing
