"""granu-pbm-plot on small files written here: the series it plots are the
ones in the files, and every chart is written as a PNG."""

import csv

from granutools import pbm_plot

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def write(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def fake_case(tmp_path):
    folder = tmp_path / "postProcessing" / "populationBalance" / "0"
    folder.mkdir(parents=True)
    write(folder / "timeSeries.csv", ["time_s", "sprayed_g", "top_gmd_um", "bottom_gmd_um", "all_gmd_um"],
          [[0, 0, 79, 79, 79], [750, 100, 150, 130, 136], [1500, 200, 260, 240, 246]])
    return tmp_path


def test_gmd_series_reads_every_compartment(tmp_path):
    rows = pbm_plot.read_csv(fake_case(tmp_path) / "postProcessing/populationBalance/0/timeSeries.csv")
    sprayed, series = pbm_plot.gmd_series(rows)
    assert sprayed == [0.0, 100.0, 200.0]
    assert series["all"] == [79.0, 136.0, 246.0]
    assert set(series) == {"top", "bottom", "all"}


def test_gmd_chart_and_its_csv(tmp_path):
    case = fake_case(tmp_path)
    measured = tmp_path / "measured.csv"
    write(measured, ["batch", "solution_sprayed_g", "gmd_um", "gsd"], [[0, 0, 72.7, 1.91], [2, 200, 354.44, 1.5], [1, 200, 290.3, 1.74]])
    assert pbm_plot.measured_gmd(measured, 2) == ([0.0, 200.0], [72.7, 354.44])
    out = tmp_path / "gmd.png"
    pbm_plot.main(["gmd", str(case), "--measured", str(measured), "--batch", "2", "-o", str(out)])
    assert out.read_bytes()[:8] == PNG_SIGNATURE
    rows = pbm_plot.read_csv(tmp_path / "gmd.csv")
    assert [float(r["all_gmd_um"]) for r in rows] == [79.0, 136.0, 246.0]


def test_accuracy_and_stability_charts(tmp_path):
    acc = tmp_path / "accuracy_cost.csv"
    write(acc, ["method", "setting", "q", "bins", "wall_s", "evaluations", "l1_error", "m0_error"],
          [["explicitEuler", 0.1, 2, 57, 0.001, 78, 0.06, 0.05], ["dormandPrince54", 1e-5, 2, 57, 0.002, 344, 0.005, 7e-7]])
    stab = tmp_path / "stability.csv"
    write(stab, ["method", "setting", "failed", "evaluations", "m0_error", "l1_error", "m1_drift"],
          [["explicitEuler", 0.1, 0, 78, 0.05, 0.06, 1e-16], ["explicitEuler", 2, 1, 4, 0, 0, 0],
           ["dormandPrince54", 0.01, 0, 74, 0.002, 0.008, 2e-16]])
    for chart, path in (("accuracy", acc), ("stability", stab)):
        out = tmp_path / f"{chart}.png"
        pbm_plot.main([chart, str(path), "-o", str(out)])
        assert out.read_bytes()[:8] == PNG_SIGNATURE
