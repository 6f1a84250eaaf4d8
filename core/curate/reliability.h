#pragma once
// Reliability coefficients of several coders (annotators) judging the same units: Krippendorff's α with any distance
// (missing values allowed), Cohen's κ for two coders, Fleiss' κ for more. Values are category indices.

#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace ogsgg {

/** One unit: the value each coder gave it (a category ≥ 0), or none (the coder did not judge it). */
using CodedUnit = std::vector<std::optional<int>>;

/** δ²(c, k) of two values: 0 for equal ones, 1 for different ones when nominal. */
using ValueDistance = std::function<double(int, int)>;

struct Alpha {
  double alpha = 1;    // 1 − D_o / D_e; 1 when there is no expected disagreement (every pairable value the same)
  double pairable = 0; // n: the values in units that at least two coders judged
  size_t units = 0;    // those units
};

/** The coincidence matrix of Krippendorff's α, filled unit by unit, so that many units of one kind (every coder gives
    the same value) are counted without being listed. */
class Coincidences {
 public:
  /** A unit's values (one per coder who judged it, each ≥ 0); fewer than two: not pairable, nothing added. */
  void addUnit(const std::vector<int>& values);
  /** `count` units that m coders all gave `value`. */
  void addIdentical(int value, int m, double count);
  void add(const Coincidences& other);
  Alpha alpha(const ValueDistance& distance = {}) const;

 private:
  double& at(int c, int k);
  // Dense over the values 0 … side − 1 (values here are categories: small numbers), grown as values come.
  std::vector<double> m_o;
  int m_side = 0;
  size_t m_units = 0;
};

/**
 * Krippendorff's α from the coincidence matrix: a unit judged by m ≥ 2 coders adds 1/(m − 1) for each ordered pair of
 * its values from different coders; D_o = Σ o_ck δ²(c, k) / n, D_e = Σ n_c n_k δ²(c, k) / (n (n − 1)). Units with fewer
 * than two values are not pairable and count for nothing. `distance` null: nominal.
 */
Alpha krippendorffAlpha(const std::vector<CodedUnit>& units, const ValueDistance& distance = {});

/** Cohen's κ of two coders' categories for the same items, (p_o − p_e) / (1 − p_e); 1 when p_e = 1 and they agree. */
double cohenKappa(const std::vector<std::pair<int, int>>& pairs);

/** Fleiss' κ of units each judged by the same number r ≥ 2 of coders: `counts[u][c]`, how many put unit u in category c. */
std::optional<double> fleissKappa(const std::vector<std::vector<int>>& counts);

}  // namespace ogsgg
