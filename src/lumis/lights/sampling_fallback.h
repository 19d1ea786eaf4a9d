// "Where no exact technique exists for a mode, the light says so and falls back to the next
// one": an area light asked for projected-solid-angle sampling on a shape that has none (a
// sphere, a disk) samples by solid angle, and says so once per process and kind of shape, on
// stderr, however many such lights a scene holds.
#pragma once

#include <string>
#include <string_view>

#include "lumis/lights/light.h"

namespace lumis {

// The warning's text: "warning: disk lights have no projected sampling; they sample by
// solid-angle".
std::string sampling_fallback_message(std::string_view kind, AreaSampling asked, AreaSampling used);
// Prints that message on stderr the first time this (kind, asked) pair is given; thread-safe.
// Returns whether it printed.
bool warn_sampling_fallback(std::string_view kind, AreaSampling asked, AreaSampling used);

} // namespace lumis
