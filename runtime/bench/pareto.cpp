#include "bench/pareto.h"

#include <cmath>

namespace tether::bench {

std::vector<bool> pareto_front(const std::vector<double> &time, const std::vector<double> &error) {
    const size_t n = time.size();
    std::vector<bool> front(n, true);
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(error[i])) {
            front[i] = false;  // a diverged run is never worth choosing
            continue;
        }
        for (size_t j = 0; j < n && front[i]; ++j)
            if (j != i && time[j] <= time[i] && error[j] <= error[i] && (time[j] < time[i] || error[j] < error[i]))
                front[i] = false;
    }
    return front;
}

}  // namespace tether::bench
