// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchJob.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "tests/bench/BenchMachine.h"
#include "tests/bench/BenchReport.h"
#include "tests/bench/vtk/VtkBenchImage.h"
#include "tests/bench/vtk/VtkBenchMappers.h"
#include "tests/bench/vtk/VtkBenchProcess.h"
#include "tests/bench/vtk/VtkBenchScenes.h"
#include "tests/bench/vtk/VtkBenchTables.h"
#include "tests/plugins/support/VtkScene.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

namespace tessera::vtkbench {
namespace {

// The columns that name a job, first in every row the job writes.
bench::CsvTable::Row& setJobKey(bench::CsvTable::Row&& row, const Job& job, bool shaded) {
  return row.set("scene", job.scene)
      .set("preset", job.preset)
      .set("shaded", shaded)
      .set("projection", job.projection)
      .set("mapper", job.mapper);
}

}  // namespace
namespace {

namespace fs = std::filesystem;

double timedRender(vtkRenderWindow* w) {
  const auto t0 = bench::Clock::now();
  w->Render();
  w->WaitForCompletion();
  return bench::msSince(t0);
}

std::string glRenderer(vtkRenderWindow* w) {
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(w);
  if (!gl) return "unknown";
  std::istringstream text(gl->ReportCapabilities());
  const std::string key = "OpenGL renderer string:";
  for (std::string line; std::getline(text, line);)
    if (line.rfind(key, 0) == 0) return line.substr(line.find_first_not_of(' ', key.size()));
  return "unknown";
}

struct FrameWriter {
  bench::CsvTable table;
  Job job;
  bool shaded;
  void add(const char* frame, const OrbitStep& o, int size, double ms, double raycastMs) {
    setJobKey(table.add(), job, shaded)
        .set("frame", frame)
        .set("view", o.index)
        .set("segment", o.segment)
        .set("azimuth", o.azimuth)
        .set("elevation", o.elevation)
        .set("width", size)
        .set("height", size)
        .set("render_ms", ms)
        .set("tessera_raycast_ms", raycastMs);
  }
};

// The window and GL context made with the volume hidden, then the camera of view 0 again.
void prepareWindow(testing::VtkScene& vs, const render::View& view0) {
  vs.volume->VisibilityOff();
  vs.window->Render();
  vs.volume->VisibilityOn();
  vs.setView(view0);
}

struct Measured {
  double firstMs = 0.0, otherCpu = 0.0, tfEditMs = 0.0;
  MemorySample before, after;
  bool peakReset = false;
};

// The first frame, then every view of the orbit, one row each.
Measured timeOrbit(testing::VtkScene& vs, const std::vector<OrbitStep>& orbit, int size,
                   FrameWriter& frames) {
  Measured m;
  m.before = readMemory();
  m.peakReset = resetPeakRss();
  const bench::CpuSample cpu0 = bench::sampleCpu();
  m.firstMs = timedRender(vs.window);
  frames.add("first", orbit[0], size, m.firstMs, tesseraRaycastMs(vs.mapper));
  for (const auto& o : orbit) {
    vs.setView(o.view);
    // View 0 repeats the first frame's camera: Tessera's mapper would redraw its last image instead
    // of casting (vtkTesseraVolumeMapper's frame reuse), so the volume is marked modified to time a
    // cast of that view like every mapper's.
    if (&o == &orbit.front()) vs.volume->Modified();
    const double ms = timedRender(vs.window);
    frames.add("orbit", o, size, ms, tesseraRaycastMs(vs.mapper));
  }
  m.otherCpu = bench::otherCores(cpu0, bench::sampleCpu());
  m.after = readMemory();
  return m;
}

// The latency of a transfer-function edit, as when a user drags the opacity ramp: every opacity node
// moves by 1% of the scalar range, then back, kTfEdits times on view 0; the median of the Render after
// each edit. The last edit restores the nodes exactly, so the accuracy capture sees the preset's function.
double timeTfEdits(testing::VtkScene& vs, const OrbitStep& view0, int size, FrameWriter& frames) {
  constexpr int kTfEdits = 6;
  vtkPiecewiseFunction* opacity = vs.volume->GetProperty()->GetScalarOpacity();
  const int n = opacity->GetSize();
  std::vector<std::array<double, 4>> nodes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) opacity->GetNodeValue(i, nodes[std::size_t(i)].data());
  double range[2];
  opacity->GetRange(range);
  const double shift = 0.01 * std::max(range[1] - range[0], 1.0);
  vs.setView(view0.view);
  timedRender(vs.window);  // the view itself is not part of the edit's cost
  std::vector<double> ms;
  for (int k = 0; k < kTfEdits; ++k) {
    // Shifting every node keeps them ordered; the nodes are set from the last one down when moving
    // right so that no node passes its neighbour.
    for (int j = 0; j < n; ++j) {
      const int i = k % 2 == 0 ? n - 1 - j : j;
      std::array<double, 4> node = nodes[std::size_t(i)];
      if (k % 2 == 0) node[0] += shift;
      opacity->SetNodeValue(i, node.data());
    }
    ms.push_back(timedRender(vs.window));
    frames.add("tf-edit", view0, size, ms.back(), tesseraRaycastMs(vs.mapper));
  }
  return bench::summarize(ms).median;
}

// View 0 at the accuracy size, captured to <out>/images/<id>.ppm; the file name, or "" without accuracy.
std::string captureAccuracyView(const Config& c, const Job& job, const volume::Geometry& g,
                                testing::VtkScene& vs) {
  const int size = accuracySize(c);
  if (size <= 0) return "";
  vs.setView(makeOrbit(g, orbitSpec(c, job, size, 1))[0].view);
  const std::string image = job.id() + ".ppm";
  fs::create_directories(c.out / "images");
  writePpm(vs.renderAndCapture(), c.out / "images" / image);
  return image;
}

void writeJobRow(const Config& c, const Job& job, bool shaded, const Measured& m, testing::VtkScene& vs,
                 const std::string& image) {
  bench::CsvTable info(job.id() + "-job", jobColumns());
  setJobKey(info.add(), job, shaded)
      .set("first_frame_ms", m.firstMs)
      .set("tf_edit_ms", m.tfEditMs)
      .set("rss_before_mib", m.before.rssMiB)
      .set("peak_rss_mib", m.after.peakMiB)
      .set("peak_reset", m.peakReset)
      .set("brick_builds", tesseraBrickBuilds(vs.mapper))
      .set("other_cpu", m.otherCpu)
      .set("gl_renderer", glRenderer(vs.window))
      .set("accuracy_image", image)
      .set("sample_distance", c.sampleDistance * mapperSpec(job.mapper).stepFactor);
  info.write(c.out / "jobs");
}

}  // namespace

int runJob(const Config& c, const Job& job) {
  SceneData scene = loadScene(job.scene, c.dataDir, c.sharedDataDir, c.threads);
  const Preset preset = makePreset(job.preset, scene, c.sampleDistance * mapperSpec(job.mapper).stepFactor);
  const volume::Geometry geometry = scene.volume->geometry();
  const auto orbit = makeOrbit(geometry, orbitSpec(c, job, c.size, c.views));
  testing::VtkScene vs(makeMapper(job.mapper, c.sampleDistance, c.threads), scene.volume, preset.tf,
                       preset.appearance, orbit[0].view);
  scene.volume.reset();  // the window holds its own vtkImageData copy
  prepareWindow(vs, orbit[0].view);
  FrameWriter frames{bench::CsvTable(job.id() + "-frames", frameColumns()), job, preset.shaded()};
  Measured m = timeOrbit(vs, orbit, c.size, frames);
  m.tfEditMs = timeTfEdits(vs, orbit[0], c.size, frames);
  const std::string image = captureAccuracyView(c, job, geometry, vs);
  fs::create_directories(c.out / "jobs");
  frames.table.write(c.out / "jobs");
  writeJobRow(c, job, preset.shaded(), m, vs, image);
  return 0;
}

}  // namespace tessera::vtkbench
