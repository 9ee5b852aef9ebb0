"""solver/io/__init__.py: one cell format, the vectorised column writer, atomic files, the map and
table readers, the PNG writer."""

from __future__ import annotations

import csv
import io
import os
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver import SCALAR_FIELDS, InputError, load_vehicle, solve
from solver.base.grids import grid_values
from solver.cli import write_map
from solver.io import (
    atomic_text,
    format_cell,
    format_columns,
    read_json,
    read_map,
    read_table,
    write_columns,
    write_json,
    write_png,
    write_rows,
)

ROOT = Path(__file__).resolve().parents[1]


def reference_csv(columns, digits):
    """What the csv module writes for the cells formatted one by one."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    for row in zip(*columns, strict=True):
        writer.writerow([format_cell(v, digits) for v in row])
    return buffer.getvalue()


def test_one_rule_per_kind_of_cell():
    assert format_cell(True) == "True" and format_cell(np.bool_(False)) == "False"
    assert format_cell(0.1 + 0.2) == "0.3" and format_cell(np.int64(3)) == "3"
    assert format_cell(-0.0) == "0" and format_cell(np.float64(-0.0)) == "0"
    assert format_cell(float("nan")) == "nan"
    assert (format_cell(float("inf")), format_cell(-np.inf)) == ("inf", "-inf")
    assert format_cell(1234567.891, 6) == "1.23457e+06" and format_cell(None) == ""
    assert format_cell(-1e-300) == "-1e-300"    # only an exact -0.0 loses its sign


def _float32(values):
    with np.errstate(over="ignore"):        # out-of-range doubles become +-inf, as intended
        return np.array(values).astype(np.float32)


floats = st.floats(allow_nan=True, allow_infinity=True, width=64) | st.sampled_from(
    [0.0, -0.0, 5e-324, -2.5e-308, 1e16, 0.1, 123456789012.0])
text = st.text(alphabet=st.sampled_from(list("ab ,\"'\n;I") + ["é"]), max_size=6)


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 12), digits=st.sampled_from([6, 10]), data=st.data())
def test_column_formatting_matches_the_cell_rule_and_csv_quoting(n, digits, data):
    columns = [
        np.array(data.draw(st.lists(floats, min_size=n, max_size=n))),
        np.array(data.draw(st.lists(st.booleans(), min_size=n, max_size=n))),
        np.array(data.draw(st.lists(st.integers(-10**6, 10**6), min_size=n, max_size=n))),
        np.array(data.draw(st.lists(text, min_size=n, max_size=n)), dtype=object),
        _float32(data.draw(st.lists(floats, min_size=n, max_size=n))),
    ]
    assert format_columns(columns, digits) == reference_csv(columns, digits)


def test_a_carriage_return_is_quoted_too():
    # the csv module leaves a bare "\r" unquoted when the line end is "\n"; a reader would not
    assert format_columns([np.array(["a\rb"], dtype=object)]) == '"a\rb"\n'


def test_rows_and_header_are_quoted_like_the_csv_module(tmp_path):
    rows = [["a,b", 'say "hi"', -0.0, None, True], ["", "x\ny", 1e-7, 3, np.nan]]
    write_rows(tmp_path / "t.csv", ["name, quoted", "b", "c", "d", "e"], rows, 6)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["name, quoted", "b", "c", "d", "e"])
    writer.writerows([[format_cell(v, 6) for v in r] for r in rows])
    assert (tmp_path / "t.csv").read_text(encoding="utf-8") == buffer.getvalue()


@pytest.fixture(scope="module")
def grand_king_table():
    roll, radius = np.meshgrid(grid_values(0, 30, 2.5), grid_values(5, 300, 25), indexing="ij")
    with np.errstate(all="ignore"):
        return solve(load_vehicle("grand_king"), roll_deg=roll, radius_m=radius).table()


def test_a_solver_table_writes_the_bytes_of_the_cell_rule(grand_king_table, tmp_path):
    write_columns(tmp_path / "m.csv", grand_king_table)
    expected = ",".join(SCALAR_FIELDS) + "\n" + reference_csv(
        [grand_king_table[k] for k in SCALAR_FIELDS], 10)
    assert (tmp_path / "m.csv").read_text(encoding="utf-8") == expected


def test_the_map_reader_returns_the_grid_it_was_written_from(grand_king_table, tmp_path):
    write_columns(tmp_path / "m.csv", grand_king_table)
    m = read_map(tmp_path / "m.csv")
    assert m.roll_deg.tolist() == grid_values(0, 30, 2.5)
    assert m.radius_m.tolist() == grid_values(5, 300, 25)
    assert m["valid"].dtype == bool and m["valid"].shape == (13, 12)
    assert m["valid"].ravel().tolist() == grand_king_table["valid"].tolist()
    speed = np.asarray(grand_king_table["speed_kmh"], float).reshape(13, 12)
    assert np.allclose(m["speed_kmh"], speed, rtol=1e-9, equal_nan=True)
    assert m["region"].ravel().tolist() == grand_king_table["region"].tolist()


def test_the_map_reader_names_a_bad_cell_and_refuses_a_missing_file(grand_king_table, tmp_path):
    path = tmp_path / "m.csv"
    write_columns(path, grand_king_table)
    lines = path.read_text().splitlines()
    lines[3] = lines[3].replace(",True,", ",yes,", 1)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"m.csv: line 4, column 'valid' = 'yes'"):
        read_map(path)
    with pytest.raises(InputError, match=r"absent.csv: cannot read \(No such file"):
        read_map(tmp_path / "absent.csv")
    (tmp_path / "short.csv").write_text("roll_deg,radius_m\n0,5\n")
    with pytest.raises(InputError, match="column 'valid' is missing"):
        read_map(tmp_path / "short.csv")


def test_the_table_reader_returns_what_write_rows_wrote_and_refuses_a_broken_file(tmp_path):
    path = tmp_path / "t.csv"
    write_rows(path, ["name", "value", "note"], [["a", 1.5, None], ["b, c", float("nan"), "x"]])
    assert read_table(path, required=["name"]) == [
        {"name": "a", "value": "1.5", "note": ""}, {"name": "b, c", "value": "nan", "note": "x"}]
    with pytest.raises(InputError, match=r"t.csv: line 1: column 'unit' is missing"):
        read_table(path, required=["name", "unit"])
    with pytest.raises(InputError, match=r"absent.csv: cannot read \(No such file"):
        read_table(tmp_path / "absent.csv")    # an absent table is never read as empty
    (tmp_path / "short.csv").write_text("a,b\n1,2\n3\n")
    with pytest.raises(InputError, match=r"short.csv: line 3: 1 cells: expected 2"):
        read_table(tmp_path / "short.csv")
    (tmp_path / "empty.csv").write_text("")
    with pytest.raises(InputError, match=r"empty.csv: empty file"):
        read_table(tmp_path / "empty.csv")
    (tmp_path / "latin.csv").write_bytes(b"a\n\xe9\n")
    with pytest.raises(InputError, match=r"latin.csv: line 2: byte 0xe9 is not UTF-8"):
        read_table(tmp_path / "latin.csv")
    with pytest.raises(InputError, match=r"absent.json: cannot read"):
        read_json(tmp_path / "absent.json")


def test_a_png_is_deterministic_and_written_whole(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for name in ("a.png", "b.png"):
        fig, ax = plt.subplots()
        ax.plot([0, 1], [1, 0])
        write_png(tmp_path / "sub" / name, fig)
    assert (tmp_path / "sub/a.png").read_bytes() == (tmp_path / "sub/b.png").read_bytes()
    assert sorted(p.name for p in (tmp_path / "sub").iterdir()) == ["a.png", "b.png"]


def test_the_palette_png_has_the_pixels_savefig_draws(tmp_path):
    """write_png quantises the Agg canvas it draws at savefig.dpi; savefig's own PNG of the
    same figure, quantised the same way, must give the same pixels (the style's layout engine,
    contours, a colour bar, text and a legend included)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from PIL import Image

    def figure():
        fig, axes = plt.subplots(1, 2, figsize=(6.3, 2.7), layout="constrained")
        x = np.linspace(0.0, 3.0, 40)
        cs = axes[0].contourf(x, x, np.sin(x)[:, None] * np.cos(x), levels=9, cmap="RdBu_r")
        fig.colorbar(cs, ax=axes[0], label="Δτ (N m)")
        axes[1].plot(x, x**2, label="V$_c$")
        axes[1].legend(loc="upper left")
        fig.suptitle("φ10 = 41.3°")
        return fig

    with matplotlib.rc_context(fname=str(ROOT / "matplotlibrc")):
        write_png(tmp_path / "a.png", figure())
        fig = figure()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", metadata={"Software": None})
        plt.close(fig)
    buf.seek(0)
    with Image.open(buf) as im:
        expected = im.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT,
                                              dither=Image.Dither.NONE)
    with Image.open(tmp_path / "a.png") as got:
        assert got.size == expected.size == (693, 297)   # 6.3 x 2.7 in at savefig.dpi 110
        assert np.array_equal(np.asarray(got.convert("RGB")),
                              np.asarray(expected.convert("RGB")))


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "t.json"
    write_json(path, {"a": 1})
    with pytest.raises(RuntimeError), atomic_text(path) as handle:
        handle.write("half a resul")
        raise RuntimeError("disk full")
    assert path.read_text() == '{"a":1}\n'
    assert [p.name for p in tmp_path.iterdir()] == ["t.json"]


@pytest.mark.parametrize("umask", [0o022, 0o077, 0o002])
def test_cli_files_get_the_umask_mode(tmp_path, umask):
    out = tmp_path / "m.csv"
    proc = subprocess.run(
        [sys.executable, "-m", "solver", "map", "grand_king", "--roll", "0:10:5",
         "--radius", "10:20:10", "--out", str(out)],
        cwd=ROOT, capture_output=True, text=True, preexec_fn=lambda: os.umask(umask))
    assert proc.returncode == 0, proc.stderr
    assert stat.S_IMODE(out.stat().st_mode) == 0o666 & ~umask


@pytest.mark.parametrize(("geometry", "workers"), [("thesis", 1), ("exact", 2)])
def test_a_chunked_map_has_the_bytes_of_one_solve(tmp_path, geometry, workers):
    vehicle = load_vehicle("grand_king")
    roll, radius = np.array(grid_values(0, 30, 1.5)), np.array(grid_values(5, 300, 15))
    options = {"bank_deg": 0.0, "geometry": geometry, "equations": "printed"}
    with np.errstate(all="ignore"):
        write_map(tmp_path / "chunked.csv", vehicle, roll, radius, options, chunk_states=50,
                  workers=workers)
        r2, R2 = np.meshgrid(roll, radius, indexing="ij")
        write_columns(tmp_path / "whole.csv", solve(vehicle, roll_deg=r2, radius_m=R2,
                                                    **options).table())
    assert (tmp_path / "chunked.csv").read_bytes() == (tmp_path / "whole.csv").read_bytes()
