#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace frictune {

// Which rows a parameter acts on. The two branches of the asymmetric Stribeck model share
// no parameter, so a model whose parameters are all per-branch has a cost that is the sum
// of one independent term per branch; a shared parameter couples them.
enum class ParameterGroup { kPositive, kNegative, kShared };

// The coordinate in which a global search moves a parameter: its value, or its natural
// logarithm for a positive parameter that spans decades (the Stribeck speeds).
enum class SearchScale { kLinear, kLog };

// One parameter of a friction model.
struct ParameterSpec {
  ParameterSpec() = default;
  ParameterSpec(std::string name_, std::string unit_, std::string meaning_,
                ParameterGroup group_ = ParameterGroup::kShared,
                SearchScale scale_ = SearchScale::kLinear, bool linear_ = true)
      : name(std::move(name_)), unit(std::move(unit_)), meaning(std::move(meaning_)),
        group(group_), scale(scale_), linear(linear_) {}

  std::string name;     // as in the JSON and on the command line, e.g. "vs_pos"
  std::string unit;     // SI, e.g. "rad/s"
  std::string meaning;  // what it is, in a few words
  ParameterGroup group = ParameterGroup::kShared;
  SearchScale scale = SearchScale::kLinear;
  // True when the torque is linear in this parameter once every non-linear parameter is
  // fixed: the separable solver solves these by linear least squares.
  bool linear = true;
  // Physical limit that every bound and value must respect: value >= minimum, or
  // value > minimum when `minimum_excluded` (a period that divides), and > 0 on a log
  // scale.
  double minimum = -1e300;
  bool minimum_excluded = false;
  // True when zero is a physical value although `minimum` is 0 (a damping): the
  // uncertainty then judges the parameter by its interval alone, as an effect's
  // coefficient, not also against its value as a quantity that cannot vanish.
  bool may_be_zero = false;
  double lower = 0.0;   // default search box, scaled to the data
  double upper = 0.0;
  // Where a local method starts when the data suggest nothing better: 0 for an effect's
  // linear coefficient (no effect), the paper's 2 for a Stribeck exponent; NaN for the
  // middle of the box (on its scale).
  double initial = std::numeric_limits<double>::quiet_NaN();
  // Signal that must vary in the data for this parameter to be determined, e.g.
  // "temperature" for a temperature coefficient; empty when the speed alone suffices.
  std::string needs_variation_of;
};

// Throws std::invalid_argument naming the parameter when `value` is not finite or lies
// below its physical minimum (a model that cannot be evaluated with it).
void CheckValue(const ParameterSpec& spec, double value);

// The search box of a model's parameters, in the layout's order.
struct ParameterBounds {
  std::vector<double> lower, upper;
  bool Contains(const std::vector<double>& params) const;
};

// The parameters of a friction model in order: the base model's eight of eq. (27), then
// each effect's. The only place that knows where a parameter sits, its group, its scale and
// its default bounds.
class ParameterLayout {
 public:
  ParameterLayout() = default;
  explicit ParameterLayout(std::vector<ParameterSpec> specs);

  int size() const { return static_cast<int>(specs_.size()); }
  const ParameterSpec& operator[](int i) const { return specs_[i]; }
  const std::vector<ParameterSpec>& specs() const { return specs_; }
  std::vector<std::string> Names() const;
  // Index of a parameter by name; throws std::invalid_argument listing the names.
  int IndexOf(const std::string& name) const;
  bool Has(const std::string& name) const;

  // The default box (each spec's lower and upper).
  ParameterBounds DefaultBounds() const;
  // Each parameter's `initial` value clamped into `bounds`, or the box's middle (the
  // geometric middle on a log scale).
  std::vector<double> InitialPoint(const ParameterBounds& bounds) const;
  // Throws std::invalid_argument naming the parameter whose bounds are not finite with
  // lower < upper, or that cross its physical minimum.
  void Validate(const ParameterBounds& bounds) const;
  // CheckValue of every parameter of `params`.
  void ValidateValues(const std::vector<double>& params) const;
  // Sets one parameter's bounds from "NAME=LOWER:UPPER" (the --bound option).
  void ApplyBound(const std::string& assignment, ParameterBounds* bounds) const;

  // Which parameters are searched on the log scale, as BoxProblem::log_scale takes them
  // (ToSearchCoordinates gives a point's search coordinates from it).
  std::vector<bool> LogScaled() const;
  // Cost groups for a minimiser that re-evaluates only the groups a point changed
  // (BoxProblem::block_of): {positive -> 0, negative -> 1} when no parameter is shared,
  // every parameter in group 0 otherwise.
  std::vector<int> CostBlocks() const;
  bool HasShared() const;

 private:
  std::vector<ParameterSpec> specs_;
};

}  // namespace frictune
