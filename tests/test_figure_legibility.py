"""Every figure of the report is legible on A4 (issue 24 part 4): drawn by its own figure
function from fixture data, it is checked by lib.report.legibility.check_figure at the width
the print CSS gives it (legibility.FIGURE_LAYOUTS, the layout its saver checks at save time):
no text printed smaller than 6.5 pt, none cut off at the figure's edge, no two texts
overlapping. The checker itself is tested on figures broken on purpose (a tiny font, two
overlapping labels, a cut-off title) and on the print-width model; one fixed colour range per
difference quantity is checked on the study figures (scales.DEFAULT_SCALES).

The report figures are drawn from the synthetic results of test_report_fixtures (the shapes of
docs/CONTRACT.md, with a vehicle name full of markup); the sensitivity, placement, measurement
and air figures from small tables made here in their files' column names.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from lib.report import legibility, scales  # noqa: E402

from solver.io import read_table  # noqa: E402

# --------------------------------------------------------------------------- the checker


def _problems(fig, layout="full"):
    try:
        return legibility.check_figure(fig, legibility.figure_printed_width(fig, layout))
    finally:
        plt.close(fig)


def test_a_tiny_font_is_flagged():
    """A tick label of 4 pt in a figure printed at its own width prints at about 4.6 pt."""
    fig, ax = plt.subplots(figsize=(6.0, 3.0))
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("radius (m)", fontsize=4)
    problems = _problems(fig)
    assert any("'radius (m)' prints at" in p for p in problems), problems


def test_a_figure_shrunk_by_the_page_is_flagged():
    """9 pt is legible in a figure printed at its own width, not in one 12 inches wide squeezed
    into a half-page box (the report's old contour maps)."""
    fig, ax = plt.subplots(figsize=(12.0, 8.0))
    ax.set_title("Steering torque τ (N m)", fontsize=9)
    problems = _problems(fig, "half")
    assert any("'Steering torque τ (N m)' prints at" in p for p in problems), problems


def test_overlapping_labels_are_flagged():
    fig, ax = plt.subplots(figsize=(6.0, 3.0))
    ax.text(0.5, 0.5, "region I", fontsize=9, transform=ax.transAxes)
    ax.text(0.52, 0.5, "region II", fontsize=9, transform=ax.transAxes)
    problems = _problems(fig)
    assert "texts 'region I' and 'region II' overlap" in problems, problems


def test_crowded_tick_labels_are_flagged():
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.set_xticks(range(8), [f"vehicle number {i}" for i in range(8)])
    problems = _problems(fig)
    assert any("'vehicle number 0' and 'vehicle number 1' overlap" in p for p in problems)


def test_a_cut_off_title_is_flagged():
    """The old 'ybrid A ...': a title wider than its figure, cut at the edge."""
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    fig.suptitle("Battery placement, hybrid A: a long title that does not fit", fontsize=9)
    problems = _problems(fig)
    assert any("is cut off" in p for p in problems), problems


def test_the_tick_labels_of_an_axes_switched_off_are_not_drawn():
    """An axes that only holds a legend (set_axis_off) keeps Tick objects whose labels are
    never drawn: they must not count as cut off or overlapping."""
    # the legend cell of a constrained grid: laid out without its (undrawn) tick labels, which
    # would reach beyond the figure's edge (the old check: "'1.0' is cut off")
    fig = plt.figure(figsize=(6.0, 3.0), layout="constrained")
    grid = fig.add_gridspec(1, 3)
    ax, key = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 2])
    ax.plot([0, 1], [0, 1], label="Kymco Grand King 125")
    key.set_axis_off()
    key.legend(*ax.get_legend_handles_labels(), loc="center")
    assert _problems(fig) == []
    fig, (ax, key) = plt.subplots(1, 2, figsize=(6.0, 3.0))
    key.set_xticks([0.2, 0.21], ["region I", "region II"])    # drawn: they overlap
    assert any("overlap" in p for p in _problems(fig))


def test_a_clean_figure_passes():
    """The negative tests above are not flagging everything: a plain chart has no problem."""
    fig, ax = plt.subplots(figsize=(6.0, 3.0), layout="constrained")
    ax.plot([0, 100], [0, 50], label="φ10")
    ax.set_xlabel("R_c (m)")
    ax.set_ylabel("V (km/h)")
    ax.set_title("A chart")
    ax.legend()
    assert _problems(fig) == []


def test_ticks_beyond_the_view_are_not_compared():
    """An Axis keeps Tick objects outside its view limits; they are not drawn, so a stale label
    of theirs must not count as an overlap."""
    fig, ax = plt.subplots(figsize=(6.0, 3.0), layout="constrained")
    ax.set_xlim(0, 1000)
    ax.set_xlim(0, 1)           # the 0..1000 ticks are kept but not drawn
    assert _problems(fig) == []


@pytest.mark.parametrize(("size", "layout", "want"), [
    ((6.4, 3.0), "full", legibility.COLUMN_IN),          # natural 7.33 in: the column's width
    ((3.0, 2.0), "full", 3.0 * 110 / 96),                # narrower: its natural size
    ((11.0, 8.2), "half", 0.78 * legibility.COLUMN_IN),  # 78 % of the column
    ((7.0, 16.8), "pair", 17.5 / 2.54 * 7.0 / 16.8),     # tall: its max-height decides
])
def test_printed_width_follows_the_print_css(size, layout, want):
    assert legibility.printed_width_in(*size, layout, dpi=110) == pytest.approx(want, rel=1e-3)


# --------------------------------------------------------------------------- the scales


def test_scales_come_from_the_config_over_the_defaults():
    assert scales.from_config({}) == scales.DEFAULT_SCALES
    assert scales.from_config({"report": None}) == scales.DEFAULT_SCALES
    got = scales.from_config({"report": {"scales": {"d_tau": 3}}})
    assert got == dict(scales.DEFAULT_SCALES, d_tau=3.0)
    with pytest.raises(ValueError, match="unknown key 'd_xi'"):
        scales.from_config({"report": {"scales": {"d_xi": 1}}})
    with pytest.raises(ValueError, match="not a positive number"):
        scales.from_config({"report": {"scales": {"d_tau": -1}}})


# --------------------------------------------------------------------------- every figure


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    """Synthetic results and their report plan (no figures drawn: each test draws its own)."""
    from test_report_fixtures import make_plan, make_results

    results, cfg, _ = make_results(tmp_path_factory.mktemp("legibility"))
    return results, make_plan(results, cfg)


def _study(key):
    def build(synthetic):
        from lib.report import studyfigs

        from workflow.lib import report_plan

        results, plan = synthetic
        spec = next(s for s in plan["study_figures"] if s["key"] == key)
        # the tables this synthetic tree holds (a figure reads what the run writes)
        tables = {name: read_table(results / "tables" / f"{name}.csv")
                  for name in spec["tables"] if (results / "tables" / f"{name}.csv").exists()}
        job = report_plan.figure_job(plan, key)
        return studyfigs.MAKERS[spec["type"]](results, job, spec, tables), \
            studyfigs.figure_id(spec)
    return build


def _variant(vid, which):
    def build(synthetic):
        from lib.report import data as rd
        from lib.report import rv_plane, variantfigs

        results, plan = synthetic
        rv_plane.configure(plan)
        m, label = rd.load_map(results, vid), variantfigs.label(plan, vid)
        if which == "maps":
            return rv_plane.maps_figure(m, label), "fig-maps-"
        return rv_plane.chart_figure(m, rd.load_lines(results, vid), label), "fig-chart-"
    return build


OUTPUT_NAMES = ("phi10", "torque_R30_phi15", "ratio_R30_phi15", "torque_gradient_V50")
PARAMETERS = ("C_lambda_scale_r", "m_r", "h_r", "epsilon_deg", "I_r_scale", "rho_f", "t0_f",
              "M1_f", "C_phi_f", "b_r", "p", "l_z")


def _sensitivity(which):
    def build(_):
        from lib import sensitivity_figures as sf

        rng = np.random.default_rng(1)
        idx, conv, torn = [], [], []
        for out in OUTPUT_NAMES:
            s = np.sort(rng.dirichlet(np.ones(len(PARAMETERS))))[::-1]
            for rank, (par, v) in enumerate(zip(PARAMETERS, s, strict=True), 1):
                idx.append({"output": out, "parameter": par, "rank": str(rank), "S1": str(v),
                            "S1_low": str(v - 0.05), "S1_high": str(v + 0.05),
                            "ST": str(v + 0.01), "ST_low": str(v - 0.04),
                            "ST_high": str(v + 0.06)})
                for n in (32, 64, 128, 256):
                    conv.append({"output": out, "parameter": par, "sample_size": str(n),
                                 "S1": str(v), "ST": str(v * (1 + 1 / n))})
                high = "nan" if par == "rho_f" else str(24 + 3 * v)
                torn.append({"output": out, "parameter": par, "output_nominal": "24",
                             "output_low": str(24 - 3 * v), "output_high": high,
                             "low_reason": "", "high_reason":
                             "crown_radius_negative (rho_f, r_f)" if par == "rho_f" else ""})
        if which == "indices":
            return sf.indices_figure(idx, {"sample_size": 1024}), "fig-sens-indices"
        if which == "convergence":
            return sf.convergence_figure(conv, idx), "fig-sens-convergence"
        return sf.tornado_figure(torn), "fig-sens-tornado"
    return build


def _placement(_):
    from lib import placement_figures as pf

    xs, zs = np.linspace(0.15, 0.8, 14), np.linspace(0.2, 0.65, 10)
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    grid = {"x_m": X.ravel(), "z_m": Z.ravel()}
    for k, (key, _title) in enumerate(pf.PANELS):
        values = 23.5 + 0.3 * X - 0.2 * Z * (k + 1)
        grid[key] = np.where((X > 0.7) & (Z > 0.55), np.nan, values).ravel()
    positions = [{"position": p, "x_m": x, "z_m": z} for p, x, z in
                 (("engine_bay", 0.3, 0.3), ("footboard", 0.72, 0.25), ("trunk", 0.35, 0.62))]
    # the default run's longest label (its title was cut off at both edges)
    summary = {"label": "Hybrid A (hub motor, two batteries on the footboard) = Hybrid B "
                        "(hub motor, two batteries in the rear trunk)",
               "pack_mass_kg": 16.0, "positions": positions,
               "optimum": {"feasible": True, "x_m": 0.79, "z_m": 0.22}}
    return pf.contour_figure(grid, summary), "fig-place-"


def _aero(kind):
    def build(_):
        from lib import aero_figures as af

        speeds, radii = np.arange(20.0, 121.0, 10.0), np.arange(10.0, 301.0, 10.0)
        V, R = np.meshgrid(speeds, radii, indexing="ij")
        if kind == "aero":
            ok = V < 40 + 0.35 * R
            t = {"speed_kmh": V.ravel(), "radius_m": R.ravel(),
                 "delta_torque_Nm": np.where(ok, 0.5 * (V / 120) ** 2, np.nan).ravel(),
                 "delta_roll_deg": np.where(ok, -0.08 * (V / 120) ** 2, np.nan).ravel()}
            line = {"radius_m": list(radii), "speed_kmh": list(40 + 0.35 * radii)}
            summary = {"phi10_line": {"none": line, "air": line},
                       "phi10_deg": {"none": 24.41, "air": 24.40}}
            return af.aero_maps_figure(t, summary), "fig-aero-maps"
        a = np.linspace(-4.0, 2.0, 25)
        sp = np.repeat([30.0, 60.0, 90.0], a.size)
        aa = np.tile(a, 3)
        t = {"speed_kmh": sp, "accel_mps2": aa, "valid": aa > -3.8,
             "steering_torque": -0.8 + 0.3 * aa}
        for k, p in enumerate(af.PART_LABELS):
            t[f"tau_{p}"] = (k - 4) * 0.5 + 0.2 * k * aa * sp / 90
        summary = {"speeds": [{"speed_kmh": s} for s in (30.0, 60.0, 90.0)], "radius_m": 50.0,
                   "span_max": {p: 1.0 for p in af.PART_LABELS}}
        return af.accel_parts_figure(t, summary), "fig-accel-parts"
    return build


def _measurement(_):
    from lib import measurement_figures as mf

    from solver.studies.measure.files import OUTPUTS

    roll = np.linspace(5.0, 35.0, 13)
    tables = {}
    for key, shift in (("default", 0.1), ("calibrated", 0.02)):
        t = {"roll_deg": roll, "valid": roll < 33}
        for out in OUTPUTS:
            measured = 0.1 * roll + (out == "steering_torque_Nm")
            t[f"measured_{out}"] = measured
            t[f"sd_{out}"] = np.full(roll.size, 0.05)
            t[f"predicted_{out}"] = measured * (1 + shift)
            t[f"residual_{out}"] = -measured * shift
        tables[key] = t
    title = "Kymco Grand King 125: circle-30m — SYNTHETIC data (model + stated noise)"
    return mf.draw(tables, title), "fig-meas-"


def _stability(_):
    """The stability figure with its placement maps (the default run's layout): five vehicles
    straight, the turn vehicle at five rolls, two design spaces (rows in read_modes' and
    read_map's shapes)."""
    from lib import stability_figures as stf

    speeds = np.arange(20.0, 141.0, 10.0)
    tables, names = {}, {}
    for k, (vid, name) in enumerate((("choinori", "Tailing Choinori 50"),
                                     ("grand_king", "Kymco Grand King 125"),
                                     ("gtr", "Yamaha GTR FI 125"),
                                     ("motorcycle1", "Motorcycle 1"),
                                     ("venox", "Kymco Venox 250"))):
        rolls = (0.0, 5.0, 10.0, 15.0, 20.0) if vid == "grand_king" else (0.0,)
        rows = []
        for r in rolls:
            for v in speeds:
                for mode in ("weave", "wobble"):
                    zeta = (0.5 * np.exp(-v / 40) + 0.1 - 0.005 * r + 0.01 * k
                            if mode == "weave" else -0.001 * v + 0.01 * k)
                    # |s| from a frequency of 0.5-1.2 Hz (weave) or 6-8 Hz (wobble)
                    w = 2 * np.pi * ((0.5 + 0.005 * v) if mode == "weave" else 6 + 0.015 * v)
                    for sign in (1, -1):     # a complex pair, as read_modes gives it
                        rows.append({"speed_kmh": v, "roll_deg": r, "mode": mode,
                                     "damping_ratio": zeta, "real": -zeta * w,
                                     "imag": sign * w * np.sqrt(1 - zeta**2)})
        tables[vid] = rows
        names[vid] = name
    xs, zs = np.linspace(0.15, 0.8, 8), np.linspace(0.2, 0.65, 6)
    rows, parts = [], []
    for space in ("ev", "hybrid_a"):
        rows += [{"space": space, "x_m": x, "z_m": z, "damping_ratio": 0.04 + 0.04 * x - 0.01 * z}
                 for x in xs for z in zs]
        parts.append({"space": space, "speed_kmh": 100.0,
                      "best": {"x_m": 0.8, "z_m": 0.2},
                      "phi10_optimum": {"x_m": 0.79, "z_m": 0.22, "feasible": True}})
    return stf.stability_figure(tables, names, "grand_king", parts, rows), stf.FIGURE_ID


def _dashboard_many(_):
    """The dashboard of 30 vehicles (tests/test_report_many.py): one column of nine panels,
    which drawn at 1.05 in a row was taller than the print box and printed at 4.3 pt."""
    from lib.report import metric_charts

    vehicles = [{"name": f"Machine {i + 1:02d}", "ids": (f"m{i:02d}", f"m{i:02d}-empty"),
                 "approximate": (False, i % 7 == 0)} for i in range(30)]
    # ranges of the real metrics: tenths of a g, and torque gradients of 0-8 N m/g (whose
    # ticks crowd a flat panel)
    scale = [1.0, 20.0, 1.0, 20.0, 1.0, 20.0, 1.0, 20.0, 1.0]
    metrics = [{"title": f"metric {k} at R 10 m", "unit": "g",
                "values": [(scale[k] * (0.01 * i), None if i % 5 == 0 else 0.38 * scale[k])
                           for i in range(30)],
                "intervals": [(0.0, 0.3 * scale[k])] * 30} for k in range(9)]
    return metric_charts.dashboard_figure(vehicles, metrics, "Vehicle dashboard"), \
        "fig-dashboard"


FIGURES = {
    "dashboard of 30 vehicles": _dashboard_many,
    "maps grand_king": _variant("grand_king", "maps"),
    "maps (markup name)": _variant("evil-empty", "maps"),
    "chart grand_king": _variant("grand_king", "chart"),
    "chart (markup name)": _variant("evil-empty", "chart"),
    "chart banked": _variant("grand_king-bank10", "chart"),
    **{f"study {k}": _study(k) for k in (
        "dashboard", "tornado", "perturb_diff", "perturb_lines", "bodies_diff", "bodies_lines",
        "posture_diff", "posture_lines", "posture_speed", "bank_diff", "bank_sweep",
        "options_diff", "options_lines", "torque_parts", "validation_parity",
        "validation_matrix")},
    "sensitivity indices": _sensitivity("indices"),
    "sensitivity convergence": _sensitivity("convergence"),
    "sensitivity tornado": _sensitivity("tornado"),
    "placement": _placement,
    "air maps": _aero("aero"),
    "acceleration parts": _aero("accel"),
    "measurement": _measurement,
    "stability with placement maps": _stability,
}


# Drawn by lib/report/metric_charts.py, whose sizes and fonts are not this change's to edit
# (issue 24's fix for them is described there): expected to fail until they are drawn at
# their printed width; strict, so the mark goes when they pass.
METRIC_CHARTS: set[str] = set()   # figures still drawn too wide (none since issue 24)


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason="metric_charts.py: drawn "
                                            "wider than it prints (issue 24)"))
    if n in METRIC_CHARTS else n for n in FIGURES])
def test_every_figure_is_legible_on_a4(name, synthetic):
    fig, fig_id = FIGURES[name](synthetic)
    layout = legibility.layout_of(fig_id)
    width = legibility.figure_printed_width(fig, layout)
    problems = _problems(fig, layout)
    assert problems == [], f"{name} ({fig_id}, {layout}, printed {width:.2f} in):\n" + \
        "\n".join(problems)


def _dense_map(m):
    """A steep map (the default run's Choinori and banked Grand King near small radii): the
    steering angle and torque change fast with speed, so their contour lines crowd together
    and labels placed on every other line overlap."""
    R = np.broadcast_to(m.radius_m, m["speed_kmh"].shape)
    V = np.asarray(m["speed_kmh"], float)
    vc = 45 + 0.05 * R
    steer = np.degrees(6.0 / R) * (1 - (V / vc) ** 2)
    with np.errstate(divide="ignore"):
        xi = np.where(steer != 0, 1.0 / (1 - (V / vc) ** 2), np.inf)
    tau = 0.02 * (V**2 - (20 + 0.05 * R) ** 2) / (1 + R / 60)
    return m.with_fields(steer_deg=steer, steering_torque=tau, steering_ratio=xi)


def test_crowded_contour_labels_are_thinned(synthetic):
    """Where contour lines crowd, the maps keep only the labels that collide with no other text
    (rv_plane.label_contours), and still label every panel's lines."""
    from lib.report import data as rd
    from lib.report import rv_plane

    results, plan = synthetic
    rv_plane.configure(plan)
    fig = rv_plane.maps_figure(_dense_map(rd.load_map(results, "grand_king")), "steep map")
    kept = [len([t for t in ax.texts if t.get_visible()]) for ax in fig.axes
            if ax.get_label() != "<colorbar>"]
    assert all(n >= 2 for n in kept), kept
    assert _problems(fig) == []


# The default run's difference grids, whose titles the fixture's few variants do not reach:
# the twenty perturbations five a row (titles like 'C_lambda_r ×0.8, Δφ10 -4.5°'), the road
# bank's five variants and the model options' two (long titles over their two panels).
PERTURBED = ["p", "epsilon", "a_n", "a_n", "r_f", "r_r", "m_f", "m_r", "C_lambda_f",
             "C_lambda_r"]
GRIDS = {
    "twenty perturbations": (5, 1, [f"{par} ×{f:g}, Δφ10 {d:+.1f}°" for par in PERTURBED
                                    for f, d in ((0.8, -4.5), (1.2, 4.0))]),
    "five banks": (2, 2, [f"road bank {b} deg, Δφ10 {b / 20:+.1f}°"
                          for b in (-10, -5, 5, 10, 15)]),
    "two model options": (2, 2, [f"geometry thesis, equations {e}, Δφ10 -1.5°"
                                 for e in ("printed", "appendix")]),
}


@pytest.mark.parametrize("name", list(GRIDS))
def test_a_full_difference_grid_is_legible(name, synthetic):
    from lib.report import compare_grids, rv_plane, studyfigs

    results, plan = synthetic
    rv_plane.configure(plan)
    ncols, nq, titles = GRIDS[name]
    entry = studyfigs._differences(results, [("grand_king-p-x1.2", "grand_king")])[0]
    panels = [dict(entry, row=k // ncols, col=k % ncols, title=t)
              for k, t in enumerate(titles)]
    fig = compare_grids.diff_grid_figure(
        panels, -(-len(panels) // ncols), ncols, studyfigs.DIFF_COLUMNS[:nq],
        "Kymco Grand King 125: change from the base, same (R_c, V)",
        scale_set=scales.DEFAULT_SCALES)
    assert fig.get_figheight() <= legibility.LAYOUTS["full"][1] * 96 / 110 + 1e-9
    assert _problems(fig, legibility.layout_of("fig-perturb-diff")) == []


def test_a_long_agreement_matrix_is_legible():
    """The default run's 26 effect directions (the fixture has a few): two matrices side by
    side, within the half-width box's height."""
    from lib.report import studyfigs, validation_charts

    rows = [f"T4-{7 + k // 2}: C_lambda_r x{0.8 + 0.4 * (k % 2):g}" for k in range(18)]
    rows += [f"T5-8: rider lean out 15 deg {k}" for k in range(8)]
    columns = [c for _, c in studyfigs.AGREEMENT_COLUMNS]
    verdicts = ["agree", "disagree", "missing"]
    cells = {(i, j): {"verdict": verdicts[(i + j) % 3], "text": "↕/↓"}
             for i in range(len(rows)) for j in range(len(columns))}
    fig = validation_charts.agreement_figure(rows, columns, cells,
                                             "Effect directions: ours / thesis")
    assert len([ax for ax in fig.axes if ax.get_visible()]) == 2
    assert _problems(fig, legibility.layout_of("fig-agreement")) == []


@pytest.mark.parametrize("key", ["bodies_diff", "posture_diff", "bank_diff", "options_diff",
                                 "perturb_diff"])
def test_every_difference_figure_uses_the_one_scale(key, synthetic):
    """Each Δ colour bar spans exactly the quantity's fixed range, whatever the study's data."""
    fig, _ = _study(key)(synthetic)
    try:
        bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
        assert bars, "no colour bar"
        for cb in bars:
            name = cb.get_ylabel() or cb.get_xlabel()
            qty = next(k for k, text in scales.LABELS.items() if text == name)
            lo, hi = (cb.get_ylim() if cb.get_ylabel() else cb.get_xlim())
            lim = scales.DEFAULT_SCALES[qty]
            assert (lo, hi) == pytest.approx((-lim, lim)), (name, lo, hi)
    finally:
        plt.close(fig)
