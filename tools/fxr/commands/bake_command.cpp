#include "commands/bake_command.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>

#include "commands/progress_bar.hpp"
#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/result.hpp"
#include "fxr/radiosity/form_factors.hpp"
#include "fxr/radiosity/hemicube.hpp"
#include "fxr/radiosity/patches.hpp"
#include "fxr/radiosity/ply_writer.hpp"
#include "fxr/radiosity/progressive_solver.hpp"
#include "fxr/radiosity/vertex_radiosity.hpp"
#include "render/scene_source.hpp"

namespace fxr::tools {
namespace {

/// "" when every material can be baked: reflectance (the diffuse coefficient) within [0, 1]
/// (above 1 a surface would give back more than it receives) and some object emits.
std::string check_materials(const scene::Scene& s) {
  bool emits = false;
  for (size_t o = 0; o < s.objects.size(); ++o) {
    const scene::MaterialDesc& m = s.objects[o].material;
    if (m.vertex_colours) {
      return "objects[" + std::to_string(o) +
             "].material.vertex_colours: a vertex-coloured object has no reflectance to bake "
             "(it is already baked)";
    }
    for (int c = 0; c < 3; ++c) {
      if (m.diffuse[c] > 1) {
        std::ostringstream text;
        text << "objects[" << o << "].material.diffuse: a radiosity reflectance must be in [0, 1], "
             << "got " << m.diffuse[c] << " in channel " << c;
        return text.str();
      }
      emits = emits || m.emission[c] > 0;
    }
  }
  return emits ? std::string() : "no material has an emission: there is no light to bake";
}

/// "\rbaking [#####     ] shot 1200, unshot 0.0123 of the emitted power" on one line.
void draw_bake_progress(std::ostream& err, const radiosity::IterationReport& r, double done) {
  err << "\rbaking " << progress_cells(static_cast<int>(done * kProgressCells)) << " shot "
      << r.iteration << ", unshot " << std::setprecision(3) << r.residual
      << " of the emitted power " << std::flush;
}

}  // namespace

double bake_progress(double residual, double tolerance) {
  if (!(residual > tolerance) || !(tolerance > 0)) {
    return 1;
  }
  if (!(residual < 1)) {
    return 0;
  }
  return std::log(residual) / std::log(tolerance);  // both logs < 0, the ratio in (0, 1)
}

int run_bake(const BakeOptions& o, std::ostream& err) {
  const std::string shown = host_sim::echo_path(o.scene);
  scene::Scene s;
  const host_sim::Result loaded = load_scene_by_name(o.scene, &s);
  if (!loaded.ok()) {
    err << loaded.message() << "\n";
    return 1;
  }
  const std::string material_error = check_materials(s);
  if (!material_error.empty()) {
    err << shown << ": " << material_error << "\n";
    return 1;
  }
  if (!(o.exposure >= 0) || !std::isfinite(o.exposure)) {
    err << "--exposure must be a finite number >= 0\n";
    return 1;
  }
  // Refuse an output that cannot be written before the work, not after it.
  const host_sim::Result replaceable = host_sim::check_replaceable(o.output);
  if (!replaceable.ok()) {
    err << replaceable.message() << "\n";
    return 1;
  }
  const std::filesystem::path folder = std::filesystem::path(o.output).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) {
    err << host_sim::echo_path(o.output)
        << ": no such folder: " << host_sim::echo_path(folder.string()) << "\n";
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  radiosity::PatchOptions patch_options;
  patch_options.max_edge = o.max_edge;
  patch_options.max_patches = o.max_patches;
  radiosity::PatchMesh mesh;
  std::string error;
  if (!radiosity::build_patches(s, patch_options, &mesh, &error)) {
    err << shown << ": " << error << "\n";
    return 1;
  }
  radiosity::FormFactorOptions ff;
  ff.source_samples = o.source_samples;
  ff.target_samples = o.target_samples;
  ff.seed = o.seed;
  std::unique_ptr<radiosity::FormFactorRows> rows;
  if (o.hemicube) {
    rows = std::make_unique<radiosity::HemicubeRenderer>(
        mesh, radiosity::HemicubeOptions{o.hemicube_resolution, 0});
  } else {
    rows = std::make_unique<radiosity::FormFactorCaster>(mesh, ff);
  }
  radiosity::SolverOptions solver;
  solver.tolerance = o.tolerance;
  solver.max_iterations = o.max_iterations;
  err << "fxr bake: " << shown << ": " << mesh.patches.size() << " patches, "
      << mesh.positions.size() << " vertices\n";
  const radiosity::Solution solution = radiosity::solve_progressive(
      mesh, rows.get(), solver, [&](const radiosity::IterationReport& r) {
        if (o.progress_bar) {
          constexpr uint32_t kRedrawEvery = 25;  // shots: a row can take milliseconds
          if (r.iteration % kRedrawEvery == 0 || r.residual < o.tolerance) {
            draw_bake_progress(err, r, bake_progress(r.residual, o.tolerance));
          }
          return;
        }
        if (o.progress_every > 0 && r.iteration % o.progress_every == 0) {
          err << "fxr bake: shot " << r.iteration << ": unshot " << std::setprecision(4)
              << r.residual << " of the emitted power\n";
        }
      });
  if (o.progress_bar) {
    err << "\n";
  }
  const std::vector<radiosity::Rgb8> colours =
      radiosity::vertex_colours(radiosity::vertex_radiosity(mesh, solution.radiosity), o.exposure);
  const std::vector<uint8_t> bytes = radiosity::ply_bytes(
      mesh, colours,
      o.ascii ? radiosity::PlyEncoding::kAscii : radiosity::PlyEncoding::kBinaryLittleEndian,
      "fxr bake: radiosity per vertex");
  const host_sim::Result written = host_sim::write_file_atomic(o.output, bytes);
  if (!written.ok()) {
    err << written.message() << "\n";
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double residual = solution.residuals.empty() ? 0 : solution.residuals.back();
  err << "fxr bake: " << host_sim::echo_path(o.output) << ": " << mesh.patches.size()
      << " patches, " << solution.iterations << " shots (" << solution.rows_computed << " rows, "
      << rows->work() << "), residual " << std::setprecision(4) << residual
      << (solution.converged ? "" : " (not converged: the shot limit)") << ", " << std::fixed
      << std::setprecision(2) << seconds << " s\n";
  auto total = [](const radiosity::Rgbd& v) { return v[0] + v[1] + v[2]; };
  err << "fxr bake: power (channels summed): emitted " << std::defaultfloat << std::setprecision(6)
      << total(solution.emitted_power) << ", absorbed " << total(solution.absorbed_power)
      << ", escaped " << total(solution.escaped_power) << ", unshot "
      << total(solution.unshot_power) << "\n";
  return 0;
}

}  // namespace fxr::tools
