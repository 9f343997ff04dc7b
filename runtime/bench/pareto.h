#pragma once
// The Pareto front of (time, error) points: those no other point beats in
// both — the configurations worth choosing between.
#include <vector>

namespace tether::bench {

// front[i] is true when no j has time ≤ and error ≤ with one of them strictly less.
std::vector<bool> pareto_front(const std::vector<double> &time, const std::vector<double> &error);

}  // namespace tether::bench
