#pragma once
// Minimal assertion helpers for the ctest executables: every check prints the
// measured value, the reference and the tolerance, so a test log is also a
// record of the accuracy reached.
#include <cmath>
#include <cstdio>
#include <string>

namespace pbmtest {

class Checks {
public:
    // |measured - reference| <= tolerance * |reference|
    void relative(const std::string& what, double measured, double reference, double tolerance)
    {
        const double error = std::abs(measured - reference) / std::abs(reference);
        report(what, measured, reference, error, tolerance, error <= tolerance, "relative error");
    }
    // |measured - reference| <= tolerance
    void absolute(const std::string& what, double measured, double reference, double tolerance)
    {
        const double error = std::abs(measured - reference);
        report(what, measured, reference, error, tolerance, error <= tolerance, "absolute error");
    }
    void atMost(const std::string& what, double measured, double limit)
    {
        report(what, measured, limit, measured, limit, measured <= limit, "value (at most)");
    }
    void atLeast(const std::string& what, double measured, double limit)
    {
        report(what, measured, limit, measured, limit, measured >= limit, "value (at least)");
    }
    void isTrue(const std::string& what, bool ok)
    {
        std::printf("%s %s\n", ok ? "PASS" : "FAIL", what.c_str());
        failures_ += ok ? 0 : 1;
    }
    int exitCode() const
    {
        std::printf("%d check(s) failed\n", failures_);
        return failures_ == 0 ? 0 : 1;
    }

private:
    void report(const std::string& what, double measured, double reference, double error, double tolerance, bool ok,
                const char* kind)
    {
        std::printf("%s %s: measured %.10g, reference %.10g, %s %.3e, tolerance %.3e\n", ok ? "PASS" : "FAIL",
                    what.c_str(), measured, reference, kind, error, tolerance);
        failures_ += ok ? 0 : 1;
    }
    int failures_ = 0;
};

} // namespace pbmtest
