"""Measurement files: every kind of bad input gives one line naming file, line, column, value."""

import numpy as np
import pytest

from solver import InputError
from solver.studies.measure import discover_measurements, read_measurement
from solver.studies.measure.files import parse_measurement

GOOD = ("speed_kmh,radius_m,roll_deg,steer_deg,steer_deg_sd,steering_torque_Nm\n"
        "30,30,13.1,0.9,0.05,-2.1\n"
        "40,30,22.5,0.7,0.05,-3.0\n")


def parse(text, name="t.csv"):
    return parse_measurement(text, f"config/measurements/grand_king/{name}", "grand_king", "t")


def test_good_file_reads_inputs_outputs_and_sd():
    m = parse(GOOD)
    assert m.inputs == ("speed_kmh", "radius_m")
    assert m.outputs == ("roll_deg", "steer_deg", "steering_torque_Nm")
    np.testing.assert_array_equal(m.columns["speed_kmh"], [30, 40])
    np.testing.assert_array_equal(m.sd("steer_deg"), [0.05, 0.05])
    assert m.sd("roll_deg") is None
    assert m.warnings == ()
    assert not m.synthetic


def test_roll_and_radius_are_inputs_without_speed():
    m = parse("roll_deg,radius_m,steer_deg\n10,30,1.0\n")
    assert m.inputs == ("roll_deg", "radius_m")
    assert m.outputs == ("steer_deg",)


BAD = {
    "empty file": ("", "empty file"),
    "header only": ("speed_kmh,radius_m,roll_deg\n", "no data rows"),
    "missing radius": ("speed_kmh,roll_deg\n30,10\n", "missing column 'radius_m'"),
    "neither input": ("radius_m,steer_deg\n30,1\n", "neither 'speed_kmh' nor 'roll_deg'"),
    "no output": ("roll_deg,radius_m\n10,30\n", "no measured output"),
    "duplicate column": ("speed_kmh,radius_m,roll_deg,roll_deg\n30,30,10,10\n",
                         "column 'roll_deg' appears twice"),
    "unknown column": ("speed_kmh,radius_m,steer\n30,30,1\n", "unknown column 'steer'"),
    "NaN": ("speed_kmh,radius_m,roll_deg\n30,30,nan\n", "line 2, column 'roll_deg': value 'nan'"),
    "text": ("speed_kmh,radius_m,roll_deg\n30,thirty,10\n",
             "line 2, column 'radius_m': value 'thirty' is not a number"),
    "empty cell": ("speed_kmh,radius_m,roll_deg\n30,30,10\n40,,12\n",
                   "line 3, column 'radius_m': value '' is empty"),
    "negative radius": ("speed_kmh,radius_m,roll_deg\n30,-30,10\n",
                        "line 2, column 'radius_m': value '-30'"),
    "zero speed": ("speed_kmh,radius_m,roll_deg\n0,30,10\n", "column 'speed_kmh': value '0'"),
    "sd zero": ("speed_kmh,radius_m,roll_deg,roll_deg_sd\n30,30,10,0\n",
                "column 'roll_deg_sd': value '0'"),
    "sd without output": ("speed_kmh,radius_m,roll_deg,steer_deg_sd\n30,30,10,0.1\n",
                          "'steer_deg_sd' without its measured output"),
    "short row": ("speed_kmh,radius_m,roll_deg\n30,30\n", "line 2: 2 cells; expected 3"),
    "infinite": ("speed_kmh,radius_m,roll_deg\n30,inf,10\n", "is not finite"),
}


@pytest.mark.parametrize("kind", sorted(BAD))
def test_bad_file_one_line_naming_file_and_place(kind):
    text, expected = BAD[kind]
    with pytest.raises(InputError) as info:
        parse(text)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("config/measurements/grand_king/t.csv: ")
    assert expected in message
    assert "expected" in message


def test_non_utf8_file(tmp_path):
    path = tmp_path / "grand_king" / "t.csv"
    path.parent.mkdir()
    path.write_bytes(b"speed_kmh,radius_m,roll_deg\n30,30,10\xb0\n")
    with pytest.raises(InputError, match=r"t.csv: line 2: byte 0xb0 is not UTF-8"):
        read_measurement(path)


def test_unsafe_test_name(tmp_path):
    path = tmp_path / "grand_king" / "my test.csv"
    path.parent.mkdir()
    path.write_text(GOOD)
    with pytest.raises(InputError, match="unsafe in a path"):
        read_measurement(path)


def test_unknown_vehicle_directory(tmp_path):
    (tmp_path / "grand_kong").mkdir()
    (tmp_path / "grand_kong" / "t.csv").write_text(GOOD)
    with pytest.raises(InputError, match=r"grand_kong: directory of unknown vehicle 'grand_kong'"):
        discover_measurements(tmp_path, {"grand_king", "gtr"})


def test_discovery_reads_every_file_in_order(tmp_path):
    for name in ("b", "a"):
        (tmp_path / "grand_king").mkdir(exist_ok=True)
        (tmp_path / "grand_king" / f"{name}.csv").write_text(GOOD)
    (tmp_path / "README.md").write_text("not a test")
    found = discover_measurements(tmp_path, {"grand_king"})
    assert [(m.vehicle_id, m.test) for m in found] == [("grand_king", "a"), ("grand_king", "b")]
    assert discover_measurements(tmp_path / "absent", {"grand_king"}) == []


def test_roll_in_radians_is_a_warning_not_an_error():
    m = parse("speed_kmh,radius_m,roll_deg\n40,20,0.55\n50,20,0.78\n")
    assert len(m.warnings) == 1
    assert "column 'roll_deg'" in m.warnings[0] and "radians" in m.warnings[0]
    # the same small rolls at a speed that implies them are no warning
    assert parse("speed_kmh,radius_m,roll_deg\n5,100,0.1\n").warnings == ()


def test_synthetic_is_read_from_the_name():
    m = parse_measurement(GOOD, "x/synthetic_circle.csv", "grand_king", "synthetic_circle")
    assert m.synthetic
