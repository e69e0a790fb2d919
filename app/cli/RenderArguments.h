// SPDX-License-Identifier: MIT
#pragma once
// tessera-render's command line: one table of options (RenderArguments.cpp), each row its names, its
// value, its help line and what it sets, from which both the parser and the usage text are made.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "core/render/Isa.h"
#include "core/render/RenderSettings.h"

namespace tessera::app {

struct RenderArguments {
  std::filesystem::path scene, output, depth, saveVolume;
  bool reference = false;
  bool stats = false;
  bool alpha = false;
  bool jitter = false;
  std::optional<std::array<double, 3>> background;
  std::optional<int> threads, brickSize, subsample, width, height;
  std::optional<render::Isa> isa;
  bool noEntryPoints = false, noCellCache = false, noBrickSkipping = false, noGradientCache = false,
       noEarlyTermination = false;
  int repeat = 1;
  bool help = false, version = false;
};

// The usage text, the options' part generated from the table.
std::string renderUsage();

// Fills args from argv (--name value or --name=value); on a bad argument returns false with the reason
// in error.
bool parseRenderArguments(int argc, char** argv, RenderArguments& args, std::string& error);

// The engine options the arguments override.
void applyEngineOverrides(const RenderArguments& a, render::EngineOptions& e);

}  // namespace tessera::app
