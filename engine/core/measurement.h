#pragma once
// What every benchmark and comparison reports its times with: medians (robust to the spikes of
// a shared machine) and the load average beside them.
#include <vector>

namespace specula {

// The median of `values` (the mean of the middle two for an even count); 0 for none.
double median(std::vector<double> values);

// The 1-minute load average, -1 when the system does not say.
double load_average_1min();

}  // namespace specula
