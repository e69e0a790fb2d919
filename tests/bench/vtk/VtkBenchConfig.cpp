// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchConfig.h"

#include <algorithm>
#include <stdexcept>

#include "tests/bench/BenchReport.h"

namespace tessera::vtkbench {

Job parseJob(const std::string& spec) {
  const std::vector<std::string> parts = bench::splitFields(spec, ':');
  if (parts.size() != 4)
    throw std::invalid_argument("--job wants scene:preset:projection:mapper, got " + spec);
  return Job{parts[0], parts[1], parts[2], parts[3]};
}

std::vector<Job> plannedJobs(const Config& c) {
  std::vector<Job> jobs;
  for (const auto& scene : c.scenes)
    for (const auto& preset : c.presets)
      for (const auto& projection : c.projections)
        for (const auto& mapper : c.mappers) jobs.push_back(Job{scene, preset, projection, mapper});
  return jobs;
}

int accuracySize(const Config& c) {
  return c.accuracySize > 0 ? std::min(c.accuracySize, c.size) : 0;
}

OrbitSpec orbitSpec(const Config& c, const Job& job, int size, int views) {
  OrbitSpec o;
  o.views = views;
  o.elevations = c.elevations;
  o.allSegments = c.allSegments;
  o.parallel = job.parallel();
  o.size = size;
  o.zoom = c.zoom;
  return o;
}

}  // namespace tessera::vtkbench
