#pragma once
// beta(a, b) for two bins of one compartment, in 1/s per pair of granules.
#include <string>

namespace pbm {

class AggregationKernel {
public:
    virtual ~AggregationKernel() = default;
    virtual std::string name() const = 0;
    virtual double value(int compartment, int binA, int binB) const = 0;
};

} // namespace pbm
