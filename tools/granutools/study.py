"""granu-study: the CFD-DEM -> population balance study of the fluid bed
experiments: every batch of the design of experiments run by granulePBM on
one mechanistic schedule, the free constants calibrated against the measured
batches by least squares, predictions for the others.

    granu-study [-case STUDY] [-o OUTPUT] [--jobs 2] [--no-calibration] [--schedule FILE]

STUDY (default: the current folder) holds studyProperties, which names the
design of experiments (CSV: batch, inlet_air_temperature_C,
spray_rate_g_per_min, atomisation_pressure_bar, superdisintegrant_pct_ww),
the measured sieve GMD/GSD (CSV: batch, solution_sprayed_g, gmd_um, gsd),
the mechanistic schedule (granulePBM's format, e.g. from granu-schedule),
the case template (constant/populationBalanceProperties and
system/controlDict of granulePBM), the air-flow rule, the sampling points
and the calibration settings. For each batch the tool writes a granulePBM
case: the template with the constants, the batch's recipe, and the schedule
with the study's flowRule in place of its own; runs them on --jobs
processes; and writes into OUTPUT (default STUDY/run), only once everything
succeeded:

    results.csv        every batch, GMD and GSD at each sampling point,
                       measured values and relative errors where known
    table_6_8.csv/.md  measured against predicted, absolute relative errors
                       per batch and the mean absolute errors (Table 6.8)
    predictions.csv    the batches without measurements
    calibration.csv    one row per optimiser iteration
    constants          the calibrated constants (OpenFOAM dictionary)
    gmd_panels.png     GMD against solution sprayed, one panel per batch
    parity.png         predicted against measured, all measured points
    predictions.png    GMD of the predicted batches against solution sprayed
    batches/batchN/    the granulePBM case of each batch, with its results

The correction coefficient. Eq 6.33 as printed is linear in its inputs and
is <= 0 for 4 bar batches with this project's CFD-DEM spray residence times
(granulePBM refuses such a case), so the study replaces it with the
log-linear form of the same four terms, positive for any input:

    ln theta_cf = kA (A - <A>) + kD (D - <D>) + kR (R_Tp - <R_Tp>)
                  + kTu (tau_spray u_spray - <tau_spray u_spray>)

A (bar), D (% w/w) and u_spray (g/min) from the recipe; R_Tp (K/s, the mean
over compartments) and tau_spray (s, the spray compartments') from the
schedule, each averaged over the batch's air-flow ramp (grams sprayed as
weight); <.> is the mean over all batches of the design, so theta_cf = 1 at
the design centre and beta0 is the aggregation constant there. theta_cf is
one number per batch, passed to granulePBM as `correction { model constant;
thetaCf ...; }`.

Calibration (Levenberg-Marquardt, this module's least_squares): residuals
(GMD_model - GMD_measured)/GMD_measured at every sampling point of every
measured batch; parameters log10 beta0, log10 beta1, kA, kD, kR, kTu within
the bounds of studyProperties, from its start values. With theta_cf constant
in a batch, the batch's results depend only on beta0 theta_cf and
beta1/theta_cf, so each iteration's Jacobian needs just two runs per batch
(log10 beta0 and log10 beta1 stepped by -calibration/step, or by +step
if that run fails) besides the
runs at the point itself, which are those of the step just accepted; the columns of
the k's follow exactly by the chain rule. Stops when an accepted step lowers
the sum of squares by less than `tolerance` (relative), when the step is
shorter than `tolerance` in every parameter, or after `maxIterations`.
Each parameter's step is at most its `maxStep`; a run that fails or takes
more than `runTimeLimit` seconds of processor time (a stiff far-off trial
point) rejects the step.
"""

import argparse
import concurrent.futures
import csv
import math
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

from . import foam_dict

DOE_COLUMNS = ("batch", "inlet_air_temperature_C", "spray_rate_g_per_min",
               "atomisation_pressure_bar", "superdisintegrant_pct_ww")
MEASURED_COLUMNS = ("batch", "solution_sprayed_g", "gmd_um", "gsd")
PARAMETERS = ("log10beta0", "log10beta1", "kA", "kD", "kR", "kTu")
# Table 6.3 labels 30 and 50 C as 303 and 323 K: the same offset puts the
# 30 and 50 C batches on the design points and 40 C half-way between.
CELSIUS_TO_KELVIN = 273.0


class StudyError(ValueError):
    """Bad input: the message names the file and the key."""


# ---------------------------------------------------------------- inputs

def _read_csv(path, columns):
    if not os.path.isfile(path):
        raise StudyError(f"{path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    missing = [c for c in columns if not rows or c not in rows[0]]
    if missing:
        raise StudyError(f"{path}: missing column '{missing[0]}'")
    out = []
    for line, r in enumerate(rows, start=2):
        try:
            out.append({c: float(r[c]) for c in columns})
        except (TypeError, ValueError):
            bad = next(c for c in columns if not _is_number(r[c]))
            raise StudyError(f"{path}:{line}: column '{bad}': '{r[bad]}' is not a number") from None
    return out


def _is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


def read_doe(path):
    """{batch: recipe} from the design of experiments."""
    batches = {}
    for r in _read_csv(path, DOE_COLUMNS):
        b = int(r["batch"])
        if b in batches:
            raise StudyError(f"{path}: column 'batch': batch {b} appears twice")
        for key, low in (("spray_rate_g_per_min", 0.0), ("atomisation_pressure_bar", 0.0),
                         ("superdisintegrant_pct_ww", -1e-300)):
            if not r[key] > low:
                raise StudyError(f"{path}: column '{key}': batch {b} has {r[key]:g}, must be positive")
        batches[b] = {"inletTemperature": r["inlet_air_temperature_C"] + CELSIUS_TO_KELVIN,
                      "sprayRate": r["spray_rate_g_per_min"],
                      "atomisationPressure": r["atomisation_pressure_bar"],
                      "disintegrant": r["superdisintegrant_pct_ww"]}
    return batches


def read_measured(path):
    """{batch: {grams sprayed: (gmd um, gsd)}}; batch 0 (the pre-blend) left out."""
    measured = {}
    for r in _read_csv(path, MEASURED_COLUMNS):
        if int(r["batch"]) == 0:
            continue
        if not r["gmd_um"] > 0:
            raise StudyError(f"{path}: column 'gmd_um': batch {int(r['batch'])} has {r['gmd_um']:g}, must be positive")
        measured.setdefault(int(r["batch"]), {})[r["solution_sprayed_g"]] = (r["gmd_um"], r["gsd"])
    return measured


def _require(d, key, path, kind=float):
    if key not in d:
        raise StudyError(f"{path}: missing key '{key}'")
    v = d[key]
    if kind is float and not isinstance(v, float):
        raise StudyError(f"{path}: key '{key}': '{v}' is not a number")
    if kind is list and not isinstance(v, list):
        raise StudyError(f"{path}: key '{key}': expected a list ( ... )")
    if kind is dict and not isinstance(v, dict):
        raise StudyError(f"{path}: key '{key}': expected a dictionary {{ ... }}")
    if kind is str and not isinstance(v, str):
        raise StudyError(f"{path}: key '{key}': expected a file name")
    return v


def _allow_only(d, keys, path):
    for k in d:
        if k not in keys:
            raise StudyError(f"{path}: unknown key '{k}' (allowed: {', '.join(keys)})")


def read_study(study_dir):
    """studyProperties of a study folder, checked; file names made absolute."""
    path = os.path.join(study_dir, "studyProperties")
    if not os.path.isfile(path):
        raise StudyError(f"{path}: no such file")
    try:
        d = foam_dict.read(path)
    except foam_dict.FoamDictError as e:
        raise StudyError(str(e)) from None
    _allow_only(d, ("doe", "measured", "schedule", "template", "totalSolution", "samples",
                    "flowRule", "calibration"), path)
    s = {k: os.path.join(study_dir, _require(d, k, path, str)) for k in ("doe", "measured", "schedule", "template")}
    s["totalSolution"] = _require(d, "totalSolution", path)
    if not s["totalSolution"] > 0:
        raise StudyError(f"{path}: key 'totalSolution': must be positive")
    s["samples"] = [float(x) for x in _require(d, "samples", path, list)]
    if not s["samples"] or any(not 0 < x <= s["totalSolution"] for x in s["samples"]):
        raise StudyError(f"{path}: key 'samples': every sampling point must lie in (0, totalSolution]")
    rule = _require(d, "flowRule", path, dict)
    keys = ("initialFlow", "increasePer100g", "minFlow", "maxFlow", "updateEvery")
    _allow_only(rule, keys, f"{path}: flowRule")
    s["flowRule"] = {k: _require(rule, k, f"{path}: flowRule") for k in keys}
    if not (s["flowRule"]["updateEvery"] > 0 and s["flowRule"]["minFlow"] <= s["flowRule"]["maxFlow"]):
        raise StudyError(f"{path}: key 'flowRule': needs updateEvery > 0 and minFlow <= maxFlow")
    cal = _require(d, "calibration", path, dict)
    _allow_only(cal, ("batches", "parameters", "step", "tolerance", "maxIterations", "runTimeLimit"),
                f"{path}: calibration")
    c = {"batches": [int(b) for b in _require(cal, "batches", f"{path}: calibration", list)]}
    for k in ("step", "tolerance", "maxIterations", "runTimeLimit"):
        c[k] = _require(cal, k, f"{path}: calibration")
        if not c[k] > 0:
            raise StudyError(f"{path}: key 'calibration/{k}': must be positive")
    params = _require(cal, "parameters", f"{path}: calibration", dict)
    _allow_only(params, PARAMETERS, f"{path}: calibration/parameters")
    c["start"], c["lower"], c["upper"], c["free"], c["maxStep"] = [], [], [], [], []
    for p in PARAMETERS:
        where = f"{path}: calibration/parameters/{p}"
        entry = _require(params, p, f"{path}: calibration/parameters", dict)
        _allow_only(entry, ("start", "min", "max", "maxStep", "fixed"), where)
        start = _require(entry, "start", where)
        fixed = entry.get("fixed", "no")
        if fixed not in ("yes", "no"):
            raise StudyError(f"{where}: key 'fixed': '{fixed}' is not yes or no")
        low, high = (start, start) if fixed == "yes" else (_require(entry, "min", where), _require(entry, "max", where))
        if not low <= start <= high:
            raise StudyError(f"{where}: key 'start': {start:g} is not within [min, max] = [{low:g}, {high:g}]")
        c["start"].append(start)
        c["lower"].append(low)
        c["upper"].append(high)
        c["free"].append(fixed == "no")
        c["maxStep"].append(_require(entry, "maxStep", where))
        if not c["maxStep"][-1] > 0:
            raise StudyError(f"{where}: key 'maxStep': must be positive")
    s["calibration"] = c
    return s


def read_template(folder):
    """The granulePBM case template: populationBalanceProperties and controlDict."""
    files = {"properties": os.path.join(folder, "constant", "populationBalanceProperties"),
             "controlDict": os.path.join(folder, "system", "controlDict")}
    t = {}
    for k, p in files.items():
        if not os.path.isfile(p):
            raise StudyError(f"{p}: no such file (the study's case template)")
        try:
            t[k] = foam_dict.read(p)
        except foam_dict.FoamDictError as e:
            raise StudyError(str(e)) from None
    pbp = files["properties"]
    for path in (("aggregation", "beta0"), ("breakage", "beta1")):
        sub = t["properties"].get(path[0])
        if not isinstance(sub, dict) or path[1] not in sub:
            raise StudyError(f"{pbp}: missing key '{'/'.join(path)}' (the study calibrates it)")
    _require(t["properties"], "compartments", pbp, list)
    _require(t["properties"], "sprayCompartments", pbp, dict)
    initial = t["properties"].get("initial", {}).get("bins") if isinstance(t["properties"].get("initial"), dict) else None
    if not isinstance(initial, list) or not initial or any(not isinstance(e, list) or len(e) != 5 for e in initial):
        raise StudyError(f"{pbp}: key 'initial/bins': expected ( (compartment i j k number) ... )")
    return t


FLOW_RULE = re.compile(r"\bflowRule\s*\{[^{}]*\}")


def read_schedule(path, compartments):
    """The schedule's text and its points, checked for what the study needs."""
    if not os.path.isfile(path):
        raise StudyError(f"{path}: no such file (the mechanistic schedule)")
    with open(path) as f:
        text = f.read()
    try:
        d = foam_dict.read(path)
    except foam_dict.FoamDictError as e:
        raise StudyError(str(e)) from None
    points = _require(d, "points", path, dict)
    if not points:
        raise StudyError(f"{path}: key 'points': no design points")
    for name, p in points.items():
        where = f"{path}: points/{name}"
        _require(p, "airFlow", where)
        _require(p, "inletTemperature", where)
        for c in compartments:
            entry = _require(p, c, where, dict)
            _require(entry, "particleHeatingRate", f"{where}/{c}")
    return text, points


def schedule_with_flow_rule(text, rule):
    """The schedule text with the study's flowRule in place of its own."""
    block = "flowRule\n{\n" + "".join(f"    {k} {v:g};\n" for k, v in rule.items()) + "}"
    replaced, n = FLOW_RULE.subn(lambda _: block, text, count=1)
    return replaced if n else text + "\n" + block + "\n"


# ----------------------------------------------------- schedule averages

def flow_steps(rule, total):
    """[(air flow, grams sprayed at it)]: the flow is set every updateEvery
    grams from the grams sprayed so far, within [minFlow, maxFlow]."""
    steps, g = [], 0.0
    while g < total - 1e-9:
        flow = min(max(rule["initialFlow"] + rule["increasePer100g"] * g / 100.0, rule["minFlow"]), rule["maxFlow"])
        width = min(rule["updateEvery"], total - g)
        steps.append((flow, width))
        g += width
    return steps


def _interpolate(x, xs, ys):
    """Linear in x through (xs, ys) sorted by xs; the nearest value outside."""
    return float(np.interp(x, xs, ys))


def schedule_value(points, value_of, flow, temperature):
    """A scalar of the schedule at (flow, temperature): linear in air flow at
    each inlet temperature, then linear in temperature; nearest outside."""
    temperatures = sorted({p["inletTemperature"] for p in points.values()})
    at_t = []
    for t in temperatures:
        row = sorted((p["airFlow"], value_of(p)) for p in points.values() if p["inletTemperature"] == t)
        at_t.append(_interpolate(flow, [r[0] for r in row], [r[1] for r in row]))
    return _interpolate(temperature, temperatures, at_t)


def ramp_mean(points, value_of, rule, total, temperature):
    steps = flow_steps(rule, total)
    return sum(w * schedule_value(points, value_of, f, temperature) for f, w in steps) / sum(w for _, w in steps)


def correction_inputs(batches, points, template, rule, total, schedule_path):
    """Per batch the four inputs of the correction: A, D, R_Tp, tau_spray u_spray."""
    compartments = template["properties"]["compartments"]
    spray = template["properties"]["sprayCompartments"]
    for c in spray:
        for name, p in points.items():
            if "sprayResidenceTime" not in p.get(c, {}):
                raise StudyError(f"{schedule_path}: missing key 'points/{name}/{c}/sprayResidenceTime' "
                                 "(the spray compartment's tau_spray enters theta_cf)")
    share = sum(spray.values())

    def heating(p):
        return sum(p[c]["particleHeatingRate"] for c in compartments) / len(compartments)

    def tau(p):
        return sum(w * p[c]["sprayResidenceTime"] for c, w in spray.items()) / share

    out = {}
    for b, r in batches.items():
        t = r["inletTemperature"]
        out[b] = np.array([r["atomisationPressure"], r["disintegrant"],
                           ramp_mean(points, heating, rule, total, t),
                           ramp_mean(points, tau, rule, total, t) * r["sprayRate"]])
    return out


def initial_shares(points, compartments, flow, temperature, schedule_path):
    """Share of the granules in each compartment that the schedule's transfer
    rates of the first size class hold at steady state at (flow, temperature):
    the null vector of the rate matrix (shares leaving = shares arriving)."""
    n = len(compartments)
    Q = np.zeros((n, n))
    for i, c in enumerate(compartments):
        for j, other in enumerate(compartments):
            if i == j:
                continue
            for name, p in points.items():
                if other not in p[c].get("transferRate", {}):
                    raise StudyError(f"{schedule_path}: missing key 'points/{name}/{c}/transferRate/{other}' "
                                     "(the initial shares of the compartments come from the transfer rates)")
            Q[i, j] = schedule_value(points, lambda p: p[c]["transferRate"][other][0], flow, temperature)
        Q[i, i] = -Q[i].sum()
    # pi Q = 0 with sum(pi) = 1, least squares on the stacked system
    A = np.vstack([Q.T, np.ones(n)])
    shares, *_ = np.linalg.lstsq(A, np.r_[np.zeros(n), 1.0], rcond=None)
    if n > 1 and (np.any(shares <= 0) or not np.all(np.isfinite(shares))):
        raise StudyError(f"{schedule_path}: the transfer rates at {flow:g} m3/h leave a compartment empty")
    return dict(zip(compartments, shares))


def correction(params, inputs, centre):
    """theta_cf = exp(k . (x - <x>)) for one batch's inputs x."""
    return math.exp(float(np.dot(params[2:], inputs - centre)))


# ---------------------------------------------------------- case writing

def format_dict(d):
    return "".join(f"{k:<20}{foam_dict.format_value(v)};\n" if not isinstance(v, dict)
                   else f"{k}\n{foam_dict.format_value(v)}\n" for k, v in d.items())


HEADER = "FoamFile {{ version 2.0; format ascii; class dictionary; object {}; }}\n// Written by granu-study.\n"


def write_case(folder, template, schedule_text, recipe, total, beta0, beta1, theta, shares):
    """A granulePBM case: the template with beta0, beta1, a constant theta_cf
    and the template's initial granules shared out over the compartments
    (shares), the recipe, and the schedule (already with the study's flow rule)."""
    props = {k: (dict(v) if isinstance(v, dict) else v) for k, v in template["properties"].items()}
    bins = {}
    for entry in props["initial"]["bins"]:
        key = tuple(entry[1:4])
        bins[key] = bins.get(key, 0.0) + entry[4]
    props["initial"]["bins"] = [[c] + list(k) + [n * shares[c]] for k, n in bins.items() for c in shares]
    props["aggregation"]["beta0"] = beta0
    props["breakage"]["beta1"] = beta1
    props["correction"] = {"model": "constant", "thetaCf": theta}
    files = {
        "constant/populationBalanceProperties": props,
        "constant/recipe": {"sprayRate": recipe["sprayRate"], "totalSolution": total,
                            "atomisationPressure": recipe["atomisationPressure"],
                            "disintegrant": recipe["disintegrant"],
                            "inletTemperature": recipe["inletTemperature"]},
        "system/controlDict": template["controlDict"],
    }
    if os.path.exists(folder):
        shutil.rmtree(folder)
    for name, d in files.items():
        os.makedirs(os.path.join(folder, os.path.dirname(name)), exist_ok=True)
        with open(os.path.join(folder, name), "w") as f:
            f.write(HEADER.format(os.path.basename(name)) + format_dict(d))
    with open(os.path.join(folder, "constant", "mechanisticSchedule"), "w") as f:
        f.write(schedule_text)


# --------------------------------------------------------------- running

def granule_pbm():
    found = shutil.which("granulePBM")
    if found:
        return found
    built = os.path.join(os.environ.get("GRANU_PROJECT_DIR", ""), "build", "pbm", "granulePBM")
    if os.access(built, os.X_OK):
        return built
    raise StudyError("granulePBM not found on PATH nor in $GRANU_PROJECT_DIR/build/pbm (build pbm/ first)")


def results_path(case):
    output = "populationBalance"
    control = os.path.join(case, "system", "controlDict")
    if os.path.isfile(control):
        output = foam_dict.read(control).get("outputName", output)
    return os.path.join(case, "postProcessing", output, "0", "timeSeries.csv")


def read_series(case):
    """sprayed (g), GMD (um), GSD of all compartments from a finished case."""
    with open(results_path(case), newline="") as f:
        rows = list(csv.DictReader(f))
    return (np.array([float(r["sprayed_g"]) for r in rows]), np.array([float(r["all_gmd_um"]) for r in rows]),
            np.array([float(r["all_gsd"]) for r in rows]))


def sample(series, samples):
    """GMD and GSD at the sampling points (linear between output rows)."""
    g, gmd, gsd = series
    if g[-1] < max(samples) - 1e-6:
        raise RuntimeError(f"results end at {g[-1]:g} g, before the sampling point {max(samples):g} g")
    return np.interp(samples, g, gmd), np.interp(samples, g, gsd)


def run_case(case, exe, time_limit=None):
    """granulePBM on one case; None on success, else the end of its log.
    time_limit: processor seconds (not wall: the machine may be shared)."""
    with open(os.path.join(case, "log.granulePBM"), "w") as log:
        # the limit is set on the started process (preexec_fn is not safe with threads)
        process = subprocess.Popen([exe, "-case", case], stdout=log, stderr=subprocess.STDOUT)
        if time_limit:
            seconds = int(math.ceil(time_limit))
            try:
                resource.prlimit(process.pid, resource.RLIMIT_CPU, (seconds, seconds + 1))
            except ProcessLookupError:   # already finished
                pass
        status = process.wait()
    if status in (-signal.SIGXCPU, -signal.SIGKILL) and time_limit:
        return f"{case}: granulePBM stopped after {time_limit:g} s of processor time (calibration/runTimeLimit)"
    if status == 0:
        return None
    with open(os.path.join(case, "log.granulePBM")) as f:
        return f"{case}: granulePBM exit status {status}: " + " ".join(f.read().split()[-40:])


class BatchRunner:
    """Writes and runs batch cases on `jobs` processes."""

    def __init__(self, settings, template, schedule_text, batches, inputs, shares, jobs, exe):
        self.s, self.template, self.schedule_text = settings, template, schedule_text
        self.batches, self.inputs, self.jobs, self.exe = batches, inputs, jobs, exe
        self.centre = np.mean([inputs[b] for b in sorted(batches)], axis=0)
        self.shares = shares
        self.runs = 0

    def theta(self, params, b):
        return correction(np.asarray(params), self.inputs[b], self.centre)

    def run(self, jobs, time_limit=None):
        """jobs: [(folder, batch, params, log10 beta0 shift, log10 beta1 shift)]
        -> [(GMD, GSD) at the samples, or an error text]."""
        def one(job):
            folder, b, params, d0, d1 = job
            write_case(folder, self.template, self.schedule_text, self.batches[b], self.s["totalSolution"],
                       10.0 ** (params[0] + d0), 10.0 ** (params[1] + d1), self.theta(params, b), self.shares[b])
            err = run_case(folder, self.exe, time_limit)
            if err:
                return err
            try:
                return sample(read_series(folder), self.s["samples"])
            except (OSError, RuntimeError, KeyError) as e:
                return f"{folder}: {e}"
        self.runs += len(jobs)
        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            return list(pool.map(one, jobs))


# ------------------------------------------------------------ least squares

def least_squares(residuals_and_jacobian, residuals, x0, lower, upper, free, tolerance, max_iterations, log=None,
                  max_step=None):
    """Levenberg-Marquardt with bounds (trial points projected into the box).

    residuals_and_jacobian(x) -> (r, J) or None when the model fails at x;
    residuals(x) -> r or None. Minimises 0.5 |r|^2 over the free parameters.
    The damped step solves (J'J + lam diag(J'J)) dx = -J'r over the free
    parameters that the residuals depend on and that are not held on a
    bound by the gradient; each component is then cut to at most its
    max_step (a box trust region: far steps of a strongly non-linear model
    are rejected at a high price, and a granulePBM run that far may take
    minutes). An accepted step divides lam by 3, a rejected one (higher cost
    or a failed model) multiplies it by 4. Stops when an accepted step not
    cut short lowers the cost by less than `tolerance` relative, when every
    component of a step is below `tolerance`, or after max_iterations
    (Jacobians). Returns a dict with x,
    r, cost, iterations, evaluations and the stopping reason."""
    x = np.array(x0, float)
    lower, upper, free = np.asarray(lower, float), np.asarray(upper, float), np.asarray(free, bool)
    got = residuals_and_jacobian(x)
    if got is None:
        raise RuntimeError("the model fails at the start point")
    r, J = got
    cost = 0.5 * float(r @ r)
    lam, evaluations, reason = 1e-2, 1, "maxIterations"
    history = [(0, x.copy(), cost, lam)]
    for iteration in range(1, int(max_iterations) + 1):
        # a parameter on a bound that descent would push outward sits out this iteration
        g_all = J.T @ r
        # ... and so does one the residuals do not depend on (a zero column)
        norms = np.linalg.norm(J, axis=0)
        sensitive = norms > 1e-9 * max(norms.max(), 1e-300)
        moving = free & sensitive & ~(((x <= lower) & (g_all > 0)) | ((x >= upper) & (g_all < 0)))
        Jf = J[:, moving]
        A = Jf.T @ Jf
        g = g_all[moving]
        accepted = False
        while lam < 1e12:
            dx = np.zeros_like(x)
            dx[moving] = np.linalg.solve(A + lam * np.diag(np.maximum(np.diag(A), 1e-6 * np.diag(A).max())), -g)
            capped = False
            if max_step is not None:
                limit = np.asarray(max_step, float)
                capped = bool(np.any(np.abs(dx) > limit))
                dx = np.clip(dx, -limit, limit)
            trial = np.clip(x + dx, lower, upper)
            step = trial - x
            if np.all(np.abs(step) < tolerance):
                reason = "step below tolerance"
                break
            rt = residuals(trial)
            evaluations += 1
            if rt is not None and 0.5 * float(rt @ rt) < cost:
                accepted = True
                break
            lam *= 4.0
        if not accepted:
            if lam >= 1e12:
                reason = "no step lowers the cost"
            break
        new_cost = 0.5 * float(rt @ rt)
        # a step cut short by max_step says nothing about convergence
        small = (cost - new_cost) < tolerance * cost and not capped
        x, cost, lam = trial, new_cost, lam / 3.0
        history.append((iteration, x.copy(), cost, lam))
        if log:
            log(iteration, x, cost, lam)
        if small:
            reason = "cost reduction below tolerance"
            r = rt
            break
        if iteration == int(max_iterations):
            r = rt
            break
        got = residuals_and_jacobian(x)
        evaluations += 1
        if got is None:
            reason = "a Jacobian run failed at the accepted point"
            r = rt
            break
        r, J = got
    return {"x": x, "r": r, "cost": cost, "iterations": len(history) - 1, "evaluations": evaluations,
            "reason": reason, "history": history}


class Calibration:
    """Residuals and Jacobian of the study's calibration problem."""

    def __init__(self, runner, measured, batches, samples, step, workdir, time_limit=None):
        self.runner, self.batches, self.samples, self.h = runner, batches, samples, step
        self.time_limit = time_limit
        self.workdir = workdir
        try:
            self.target = np.concatenate([[measured[b][g][0] for g in samples] for b in batches])
        except KeyError as e:
            raise StudyError(f"measured data: batch or sampling point {e} missing for the calibration") from None
        self.errors = []
        self._last = None

    def _gmd(self, outputs):
        for o in outputs:
            if isinstance(o, str):
                self.errors.append(o)
                return None
        return np.concatenate([o[0] for o in outputs])

    def _base(self, x):
        """The runs at x: the last ones if x has not changed (the accepted trial point)."""
        if self._last is not None and np.array_equal(self._last[0], x):
            return self._last[1]
        jobs = [(os.path.join(self.workdir, f"batch{b}"), b, x, 0.0, 0.0) for b in self.batches]
        out = self.runner.run(jobs, self.time_limit)
        self._last = (np.array(x, float), out)
        return out

    def reuse(self, x, folders):
        """{batch: outputs} of the runs already made at x, their cases moved to folders."""
        if self._last is None or not np.array_equal(self._last[0], x):
            return {}
        done = {}
        for b, o in zip(self.batches, self._last[1]):
            if not isinstance(o, str):
                os.makedirs(os.path.dirname(folders[b]), exist_ok=True)
                shutil.move(os.path.join(self.workdir, f"batch{b}"), folders[b])
                done[b] = o
        return done

    def residuals(self, x):
        gmd = self._gmd(self._base(x))
        return None if gmd is None else (gmd - self.target) / self.target

    def residuals_and_jacobian(self, x):
        base = self._base(x)
        jobs = []
        for b in self.batches:
            for k, (d0, d1) in enumerate(((-self.h, 0.0), (0.0, -self.h))):
                jobs.append((os.path.join(self.workdir, f"batch{b}_{k}"), b, x, d0, d1))
        stepped = self.runner.run(jobs, self.time_limit)
        # a stepped run that fails (e.g. stiff) is tried once on the other side
        sign = [-1.0] * len(jobs)
        retry = [k for k, o in enumerate(stepped) if isinstance(o, str)]
        if retry:
            self.errors += [stepped[k] for k in retry]
            again = self.runner.run([jobs[k][:3] + (-jobs[k][3], -jobs[k][4]) for k in retry], self.time_limit)
            for k, o in zip(retry, again):
                stepped[k], sign[k] = o, 1.0
        if self._gmd(base) is None or self._gmd(stepped) is None:
            return None
        out = []
        for i in range(len(self.batches)):
            out += [base[i], stepped[2 * i], stepped[2 * i + 1]]
        n = len(self.samples)
        r = np.zeros(n * len(self.batches))
        J = np.zeros((len(r), len(x)))
        for i, b in enumerate(self.batches):
            base, down0, down1 = (out[3 * i + k][0] for k in range(3))
            rows = slice(n * i, n * (i + 1))
            t = self.target[rows]
            r[rows] = (base - t) / t
            # d r / d log10(beta0 theta) and d r / d log10(beta1 / theta)
            ga = sign[2 * i] * (down0 - base) / (self.h * t)
            gc = sign[2 * i + 1] * (down1 - base) / (self.h * t)
            dx = self.runner.inputs[b] - self.runner.centre
            J[rows, 0] = ga
            J[rows, 1] = gc
            # log10 theta = k . dx / ln 10
            J[rows, 2:] = np.outer(ga - gc, dx / math.log(10.0))
        return r, J


# ---------------------------------------------------------------- outputs

def error_table(measured, predicted, batches, samples):
    """Rows (batch, [(measured, predicted, |rel err|) per sample], batch mean)
    and the mean absolute error per sample and overall."""
    rows, per_sample = [], [[] for _ in samples]
    for b in batches:
        cells = []
        for j, g in enumerate(samples):
            m, p = measured[b][g][0], predicted[b][0][j]
            e = abs(p - m) / m
            cells.append((m, p, e))
            per_sample[j].append(e)
        rows.append((b, cells, float(np.mean([c[2] for c in cells]))))
    means = [float(np.mean(e)) for e in per_sample]
    return rows, means, float(np.mean([e for es in per_sample for e in es]))


def write_outputs(out, settings, batches, measured, predicted, series, result, constants, timings):
    samples = settings["samples"]
    cal = settings["calibration"]["batches"]
    others = [b for b in sorted(batches) if b not in measured]
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["batch", "inlet_air_temperature_K", "spray_rate_g_per_min", "atomisation_pressure_bar",
                    "superdisintegrant_pct_ww", "theta_cf", "solution_sprayed_g", "gmd_um", "gsd",
                    "measured_gmd_um", "measured_gsd", "gmd_relative_error"])
        for b in sorted(batches):
            r = batches[b]
            for j, g in enumerate(samples):
                m = measured.get(b, {}).get(g)
                p = predicted[b][0][j]
                w.writerow([b, r["inletTemperature"], r["sprayRate"], r["atomisationPressure"], r["disintegrant"],
                            f"{constants['theta'][b]:.6g}", f"{g:g}", f"{p:.2f}", f"{predicted[b][1][j]:.3f}",
                            "" if m is None else m[0], "" if m is None else m[1],
                            "" if m is None else f"{(p - m[0]) / m[0]:.4f}"])
    with open(os.path.join(out, "predictions.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["batch", "solution_sprayed_g", "gmd_um", "gsd"])
        for b in others:
            for j, g in enumerate(samples):
                w.writerow([b, f"{g:g}", f"{predicted[b][0][j]:.2f}", f"{predicted[b][1][j]:.3f}"])
    rows, means, overall = error_table(measured, predicted, [b for b in cal if b in measured], samples)
    with open(os.path.join(out, "table_6_8.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["batch"] + [f"{k}_{g:g}g" for g in samples for k in ("measured_um", "model_um", "abs_error")]
                   + ["mean_abs_error"])
        for b, cells, mean in rows:
            w.writerow([b] + [f"{v:.4g}" for c in cells for v in c] + [f"{mean:.4f}"])
        w.writerow(["mean"] + [x for m in means for x in ("", "", f"{m:.4f}")] + [f"{overall:.4f}"])
    head = "| batch | " + " | ".join(f"exp {g:g} g | model {g:g} g | error" for g in samples) + " | mean abs error |"
    lines = [head, "|" + " --- |" * (2 + 3 * len(samples))]
    for b, cells, mean in rows:
        lines.append(f"| {b} | " + " | ".join(f"{m:.1f} | {p:.1f} | {100 * e:.1f} %" for m, p, e in cells)
                     + f" | {100 * mean:.1f} % |")
    lines.append("| mean | " + " | ".join(f" | | {100 * m:.1f} %" for m in means) + f" | {100 * overall:.1f} % |")
    with open(os.path.join(out, "table_6_8.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "calibration.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["iteration"] + list(PARAMETERS) + ["sum_of_squares", "damping"])
        for it, x, cost, lam in result["history"]:
            w.writerow([it] + [f"{v:.6g}" for v in x] + [f"{2 * cost:.6g}", f"{lam:.3g}"])
    x = result["x"]
    centre = constants["centre"]
    with open(os.path.join(out, "constants"), "w") as f:
        f.write(HEADER.format("constants"))
        f.write(f"// {result['reason']} after {result['iterations']} iterations, {timings['runs']} granulePBM runs\n")
        f.write(f"// wall time: calibration {timings['calibration_s']:.1f} s, all batches {timings['batches_s']:.1f} s;"
                f" processor time of the runs {timings['cpu_s']:.1f} s\n")
        f.write(f"beta0               {10 ** x[0]:.6g};   // aggregation, eq 6.27 (at theta_cf = 1)\n")
        f.write(f"beta1               {10 ** x[1]:.6g};   // breakage, eq 6.37\n")
        for name, value, unit in zip(("kA", "kD", "kR", "kTu"), x[2:], ("1/bar", "1/(% w/w)", "s/K", "min/(g s)")):
            f.write(f"{name:<20}{value:.6g};   // {unit}\n")
        f.write("centre              (" + " ".join(f"{v:.6g}" for v in centre) + ");   // <A> <D> <R_Tp> <tau u>\n")
        f.write(f"meanAbsoluteError   {overall:.6g};\n")
        f.write("meanAbsoluteErrorPerSample (" + " ".join(f"{m:.6g}" for m in means) + ");\n")
    plot(out, settings, batches, measured, predicted, series, others)
    return rows, means, overall


def plot(out, settings, batches, measured, predicted, series, others):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def label(b):
        r = batches[b]
        return (f"batch {b}: {r['inletTemperature'] - CELSIUS_TO_KELVIN:g} C, {r['sprayRate']:g} g/min, "
                f"{r['atomisationPressure']:g} bar, {r['disintegrant']:g} %")

    def finish(fig, ax, xlabel, ylabel, name):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)

    order = sorted(batches)
    cols = 5 if len(order) > 4 else len(order)
    nrows = -(-len(order) // cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(3.2 * cols, 2.9 * nrows), sharex=True, sharey=True, squeeze=False)
    for ax, b in zip(axes.flat, order):
        g, gmd, _ = series[b]
        ax.plot(g, gmd, "-", color="C0", label="model" if b in measured else "model (predicted)")
        if b in measured:
            pts = sorted(measured[b].items())
            ax.plot([p[0] for p in pts], [p[1][0] for p in pts], "ko", label="measured")
        ax.set_title(label(b).replace(": ", "\n"), fontsize=7)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, loc="upper left")
    for ax in axes.flat[len(order):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("solution sprayed (g)")
    for ax in axes[:, 0]:
        ax.set_ylabel("GMD (um)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gmd_panels.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(4.6, 4.4))
    top = 0.0
    for b in sorted(measured):
        if b not in predicted:
            continue
        m = [measured[b][g][0] for g in settings["samples"]]
        ax.plot(m, predicted[b][0], "o", label=f"batch {b}")
        top = max(top, max(m), max(predicted[b][0]))
    top *= 1.1
    ax.plot([0, top], [0, top], "k-", lw=0.8)
    ax.plot([0, top], [0, 1.1 * top], "k:", lw=0.8, label="+/- 10 %")
    ax.plot([0, top], [0, 0.9 * top], "k:", lw=0.8)
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    finish(fig, ax, "measured GMD (um)", "predicted GMD (um)", "parity.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    for b in others:
        g, gmd, _ = series[b]
        ax.plot(g, gmd, "-", label=label(b))
        ax.plot(settings["samples"], predicted[b][0], "o", color=ax.lines[-1].get_color())
    finish(fig, ax, "solution sprayed (g)", "predicted GMD (um)", "predictions.png")


# ------------------------------------------------------------------ main

def _children_cpu():
    """Processor time (user + system) of the finished child processes, s."""
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def run_study(study_dir, out, jobs, calibrate=True, schedule=None, say=lambda m: print(m, flush=True)):
    study_dir = os.path.abspath(study_dir)
    s = read_study(study_dir)
    if schedule:
        s["schedule"] = os.path.abspath(schedule)
    batches = read_doe(s["doe"])
    measured = read_measured(s["measured"])
    template = read_template(s["template"])
    compartments = template["properties"]["compartments"]
    text, points = read_schedule(s["schedule"], compartments)
    for b in s["calibration"]["batches"]:
        if b not in batches:
            raise StudyError(f"{os.path.join(study_dir, 'studyProperties')}: key 'calibration/batches': "
                             f"batch {b} is not in {s['doe']}")
        for g in s["samples"]:
            if g not in measured.get(b, {}):
                raise StudyError(f"{s['measured']}: batch {b} has no measurement at {g:g} g (calibration needs it)")
    inputs = correction_inputs(batches, points, template, s["flowRule"], s["totalSolution"], s["schedule"])
    exe = granule_pbm()
    schedule_text = schedule_with_flow_rule(text, s["flowRule"])

    out = os.path.abspath(out)
    parent = os.path.dirname(out)
    os.makedirs(parent, exist_ok=True)
    work = tempfile.mkdtemp(dir=parent, prefix=f".{os.path.basename(out)}.")
    try:
        shares = {b: initial_shares(points, compartments, s["flowRule"]["initialFlow"], r["inletTemperature"],
                                    s["schedule"]) for b, r in batches.items()}
        runner = BatchRunner(s, template, schedule_text, batches, inputs, shares, jobs, exe)
        c = s["calibration"]
        start, cpu_start = time.monotonic(), _children_cpu()
        if calibrate:
            problem = Calibration(runner, measured, c["batches"], s["samples"], c["step"],
                                  os.path.join(work, "calibration"), c["runTimeLimit"])

            def log(it, x, cost, lam):
                say(f"iteration {it}: " + " ".join(f"{n} {v:.4g}" for n, v in zip(PARAMETERS, x))
                    + f", sum of squares {2 * cost:.4g} ({time.monotonic() - start:.1f} s)")
            try:
                result = least_squares(problem.residuals_and_jacobian, problem.residuals, c["start"], c["lower"],
                                       c["upper"], c["free"], c["tolerance"], c["maxIterations"], log,
                                       c["maxStep"])
            except RuntimeError:
                raise RuntimeError("granulePBM failed at the calibration's start: " + "; ".join(problem.errors[-2:]))
            if problem.errors:
                result["reason"] += f" (last failed run: {problem.errors[-1]})"
        else:
            x = np.array(c["start"])
            result = {"x": x, "iterations": 0, "reason": "no calibration (start values)", "history": [(0, x, 0.0, 0.0)]}
        calibrated = time.monotonic()
        x = result["x"]
        folders = {b: os.path.join(work, "batches", f"batch{b}") for b in sorted(batches)}
        reused = problem.reuse(x, folders) if calibrate else {}
        remaining = [b for b in sorted(batches) if b not in reused]
        outputs = dict(reused)
        outputs.update(zip(remaining, runner.run([(folders[b], b, x, 0.0, 0.0) for b in remaining])))
        outputs = [outputs[b] for b in sorted(batches)]
        failed = [o for o in outputs if isinstance(o, str)]
        if failed:
            raise RuntimeError("granulePBM failed with the calibrated constants: " + failed[0])
        predicted = dict(zip(sorted(batches), outputs))
        series = {b: read_series(folders[b]) for b in sorted(batches)}
        finished = time.monotonic()
        shutil.rmtree(os.path.join(work, "calibration"), ignore_errors=True)
        constants = {"theta": {b: runner.theta(x, b) for b in batches}, "centre": runner.centre}
        timings = {"runs": runner.runs, "calibration_s": calibrated - start, "batches_s": finished - calibrated,
                   "cpu_s": _children_cpu() - cpu_start}
        rows, means, overall = write_outputs(work, s, batches, measured, predicted, series, result, constants, timings)
        if os.path.exists(out):
            shutil.rmtree(out)
        os.replace(work, out)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    say(f"calibration: {result['reason']} after {result['iterations']} iterations; "
        f"{timings['calibration_s']:.1f} s; all {len(batches)} batches: {timings['batches_s']:.1f} s; "
        f"{runner.runs} granulePBM runs on {jobs} processes, {timings['cpu_s']:.1f} s of processor time")
    say("constants: beta0 %.4g, beta1 %.4g, kA %.4g, kD %.4g, kR %.4g, kTu %.4g"
        % ((10 ** x[0], 10 ** x[1]) + tuple(x[2:])))
    say("mean absolute GMD error: " + ", ".join(f"{100 * m:.1f} % after {g:g} g" for m, g in zip(means, s["samples"]))
        + f"; overall {100 * overall:.1f} %")
    say(f"results in {out}")
    return {"x": x, "means": means, "overall": overall, "predicted": predicted, "batches": batches,
            "result": result, "timings": timings}


def main(argv=None):
    p = argparse.ArgumentParser(prog="granu-study", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("-case", "--case", default=".", help="study folder with studyProperties (default: .)")
    p.add_argument("-o", "--output", help="results folder (default: STUDY/run)")
    p.add_argument("--jobs", type=int, default=2, help="granulePBM processes at once (default 2)")
    p.add_argument("--no-calibration", action="store_true",
                   help="run every batch with the start values of studyProperties, no calibration")
    p.add_argument("--schedule", help="mechanistic schedule to use instead of the one studyProperties names")
    a = p.parse_args(argv)
    if a.jobs < 1:
        p.error("--jobs must be at least 1")
    try:
        run_study(a.case, a.output or os.path.join(a.case, "run"), a.jobs, calibrate=not a.no_calibration,
                  schedule=a.schedule)
    except StudyError as e:
        print(f"granu-study: input error: {e}", file=sys.stderr)
        return 1
    except RuntimeError as e:
        print(f"granu-study: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
