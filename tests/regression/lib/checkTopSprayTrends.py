"""Trends of the top-spray granulator over the design points of Table 6.3
(issue 7, section 2), from the results designPoints/Allrun keeps
(tutorials/study/topSprayDOE/designPoints: <Q>_<T>/summary and report).

- Bed expansion (bed height over settled height, granu-report) grows with
  the air flow at each inlet temperature.
- The Bottom/Top particle ratio falls as the air flow rises (the
  dissertation: about 2.6, 1.5, 1.2 at 80, 110, 130 m3/h).
- Heating rate at 323 K against 303 K at the same air flow: the air's
  properties do not depend on temperature, so the flow and the particles'
  motion are the same at both inlet temperatures, and the heat equations of
  air and particles are linear in T - T_0 with the inlet as the only
  source: R_Tp scales exactly with T_in - T_0, (323 - 293.15)/(303 - 293.15)
  = 3.03 (the dissertation: about 3). Tolerance RATIO_TOLERANCE, for the
  summary's printed digits. The same argument makes the particle numbers
  at both temperatures equal; checked too.

usage: checkTopSprayTrends.py <results-dir>
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from granuChecks import Comparison  # noqa: E402

sys.path.insert(0, os.path.join(os.environ["GRANU_PROJECT_DIR"], "tutorials", "study", "topSprayDOE", "designPoints"))
from results import read_points  # noqa: E402

INITIAL_TEMPERATURE = 293.15   # K, the scene's initialTemperature
RATIO_TOLERANCE = 1e-5       # the summary prints 8 digits; measured 2e-8 at 80 m3/h


if __name__ == "__main__":
    points = read_points(sys.argv[1])
    check = Comparison("topSprayTrends")
    # two air flows at one temperature and one point at the other: the least that checks all three
    check.condition(f"design points found ({len(points)})", len(points) >= 3)
    for temperature in sorted({p["inletTemperature"] for p in points}):
        series = [p for p in points if p["inletTemperature"] == temperature]
        if len(series) < 2:
            continue
        flows = [p["airFlow"] for p in series]
        expansion = [p["expansion"] for p in series]
        ratio = [p["bottomTopRatio"] for p in series]
        print(f"topSprayTrends: {temperature:g} K, air flow {flows} m3/h: expansion "
              f"{[round(x, 3) for x in expansion]}, Bottom/Top {[round(x, 2) for x in ratio]}")
        check.condition(f"bed expansion grows with the air flow at {temperature:g} K",
                        all(a < b for a, b in zip(expansion, expansion[1:])))
        check.condition(f"Bottom/Top falls as the air flow rises at {temperature:g} K",
                        all(a > b for a, b in zip(ratio, ratio[1:])))
    by_point = {(p["airFlow"], p["inletTemperature"]): p for p in points}
    for (flow, temperature), hot in sorted(by_point.items()):
        cool = by_point.get((flow, 303.0))
        if temperature != 323.0 or cool is None:
            continue
        expected = (323.0 - INITIAL_TEMPERATURE) / (303.0 - INITIAL_TEMPERATURE)
        check.relative(f"R_Tp(323 K) / R_Tp(303 K) at {flow:g} m3/h vs (T_in - T_0) ratio",
                       hot["heatingRate"] / cool["heatingRate"], expected, RATIO_TOLERANCE)
        check.condition(f"same particle numbers at 303 and 323 K, {flow:g} m3/h",
                        abs(hot["Bottom"] - cool["Bottom"]) < 1e-6 * (hot["Bottom"] + hot["Top"]))
    check.finish()
