#include "fxr/radiosity/progressive_solver.hpp"

#include <unordered_map>

namespace fxr::radiosity {
namespace {

double channel_sum(const Rgbd& v) { return v[0] + v[1] + v[2]; }

}  // namespace

Solution solve_progressive(const PatchMesh& mesh, FormFactorRows* caster,
                           const SolverOptions& options,
                           const std::function<void(const IterationReport&)>& progress) {
  const size_t n = mesh.patches.size();
  Solution s;
  s.radiosity.resize(n);
  s.irradiance.assign(n, Rgbd{0, 0, 0});
  std::vector<Rgbd> unshot(n);
  for (size_t i = 0; i < n; ++i) {
    const Patch& p = mesh.patches[i];
    s.radiosity[i] = p.emission;
    unshot[i] = p.emission;
    for (int c = 0; c < 3; ++c) {
      s.emitted_power[c] += p.area * p.emission[c];
    }
  }
  const double emitted = channel_sum(s.emitted_power);
  auto unshot_power = [&]() {
    Rgbd total{0, 0, 0};
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) {
        total[c] += mesh.patches[i].area * unshot[i][c];
      }
    }
    return total;
  };
  // Rows are kept: a patch is usually shot again after its neighbours light it.
  std::unordered_map<uint32_t, std::vector<double>> rows;
  s.converged = !(emitted > 0);
  while (!s.converged && s.iterations < options.max_iterations) {
    uint32_t shooter = 0;
    double most = -1;
    for (size_t i = 0; i < n; ++i) {
      const double power = mesh.patches[i].area * channel_sum(unshot[i]);
      if (power > most) {
        most = power;
        shooter = static_cast<uint32_t>(i);
      }
    }
    auto found = rows.find(shooter);
    if (found == rows.end()) {
      // Where j's row is known, reciprocity gives F_ij = F_ji A_j / A_i without rays: all
      // rows together cost each pair once (for a method whose pairs cost apart).
      const bool reciprocity = caster->pairs_cost_apart();
      std::vector<bool> known;
      if (reciprocity) {
        known.assign(n, false);
        for (const auto& [j, row_j] : rows) {
          known[j] = true;
        }
      }
      std::vector<double> f = caster->row(shooter, known);
      if (reciprocity) {
        for (const auto& [j, row_j] : rows) {
          f[j] = row_j[shooter] * mesh.patches[j].area / mesh.patches[shooter].area;
        }
      }
      found = rows.emplace(shooter, std::move(f)).first;
    }
    const std::vector<double>& f = found->second;
    const Rgbd shot = unshot[shooter];
    const double area_i = mesh.patches[shooter].area;
    double received = 0;  // sum_j F_ij
    for (size_t j = 0; j < n; ++j) {
      if (f[j] == 0) {
        continue;
      }
      received += f[j];
      const Patch& pj = mesh.patches[j];
      const double to_j = f[j] * area_i / pj.area;  // F_ji
      for (int c = 0; c < 3; ++c) {
        const double h = shot[c] * to_j;
        const double reflected = pj.reflectance[c] * h;
        s.irradiance[j][c] += h;
        s.radiosity[j][c] += reflected;
        unshot[j][c] += reflected;
        s.absorbed_power[c] += (1 - pj.reflectance[c]) * h * pj.area;
      }
    }
    for (int c = 0; c < 3; ++c) {
      s.escaped_power[c] += (1 - received) * shot[c] * area_i;
      // The shooter's own row has F_ii = 0, so what it received above is not lost here.
      unshot[shooter][c] -= shot[c];
    }
    ++s.iterations;
    const double residual = channel_sum(unshot_power()) / emitted;
    s.residuals.push_back(residual);
    s.converged = residual < options.tolerance;
    if (progress) {
      progress(IterationReport{s.iterations, shooter, residual});
    }
  }
  s.unshot_power = unshot_power();
  s.rows_computed = static_cast<uint32_t>(rows.size());
  return s;
}

}  // namespace fxr::radiosity
