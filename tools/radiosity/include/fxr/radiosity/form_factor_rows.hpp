// What the progressive solver needs of a form-factor method: the row F_i* of a shooting
// patch. Two methods give it: ray casting on the reference's BVH (form_factors.hpp) and the
// hemicube drawn by the fixed-point core's z-buffer (hemicube.hpp), each the other's check.
#ifndef FXR_RADIOSITY_FORM_FACTOR_ROWS_HPP
#define FXR_RADIOSITY_FORM_FACTOR_ROWS_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace fxr::radiosity {

class FormFactorRows {
 public:
  FormFactorRows() = default;
  FormFactorRows(const FormFactorRows&) = delete;
  FormFactorRows& operator=(const FormFactorRows&) = delete;
  FormFactorRows(FormFactorRows&&) = delete;
  FormFactorRows& operator=(FormFactorRows&&) = delete;
  virtual ~FormFactorRows() = default;

  /// F_ij for every patch j (0 for j == i). Where `skip` (empty, or one flag per patch) is
  /// set, the method may leave 0 without computing it (the caller knows it already).
  virtual std::vector<double> row(uint32_t i, const std::vector<bool>& skip) = 0;
  /// Whether F_ij is worth taking from a known row j by reciprocity (F_ij = F_ji A_j / A_i)
  /// instead: true where each pair has its own cost (rays); false where a row costs the
  /// same whatever is skipped (the hemicube), whose own rows then stay whole, as they sum
  /// to 1 in a closed scene (pair by pair the two directions differ by the method's error).
  virtual bool pairs_cost_apart() const = 0;
  /// What the rows computed so far cost, for the bake's report ("35993673 rays").
  virtual std::string work() const = 0;
};

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_FORM_FACTOR_ROWS_HPP
