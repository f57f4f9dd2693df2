"""The settings tree: one typed default per field, TOML files over it, CLI overrides, provenance."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from replay.cli import main
from replay.settings import Settings, SettingsError, parse_assignment

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"


def test_defaults_round_trip_through_toml(tmp_path: Path) -> None:
    path = tmp_path / "run.toml"
    path.write_text(Settings().to_toml())
    assert Settings.load(path) == Settings()
    assert Settings.load(path).digest() == Settings().digest()


def test_a_file_changes_only_what_it_names(tmp_path: Path) -> None:
    path = tmp_path / "run.toml"
    path.write_text('[dss]\nmode = "reset"\nwindow_s = 0\n\n[css]\ngps_sigma_m = 3\n')
    settings = Settings.load(path)
    assert settings.dss.mode == "reset" and settings.dss.window_frames(10.0) is None
    assert settings.css.gps_sigma_m == 3.0 and isinstance(settings.css.gps_sigma_m, float)
    assert settings.rcs == Settings().rcs and settings.align == Settings().align
    assert settings.digest() != Settings().digest()


@pytest.mark.parametrize(
    "text, line, words",
    [
        ("[dss]\nmode = \"carry\"\nswitch_margn = 4\n", 3, ["unknown key 'switch_margn'", "[dss]"]),
        ("[dss]\nswitch_margin = nan\n", 2, ["finite"]),
        ("[align]\nrate_hz = inf\n", 2, ["finite"]),
        ("[align]\nrate_hz = 1e7\n", 2, ["out of range"]),
        ("[dss]\nwindow_s = 1e12\n", 2, ["out of range"]),
        ("[dss]\nmode = \"fast\"\n", 2, ["expected one of"]),
        ("[align]\nblock_frames = 2.5\n", 2, ["integer"]),
        ("\n[dsss]\nmode = \"carry\"\n", 2, ["unknown section [dsss]"]),
        ("[rcs]\nintersection_radius_m = -1\n", 2, ["intersection_radius_m"]),
    ],
)
def test_bad_files_name_file_line_and_key(tmp_path: Path, text: str, line: int, words: list[str]) -> None:
    path = tmp_path / "run.toml"
    path.write_text(text)
    with pytest.raises(SettingsError) as caught:
        Settings.load(path)
    message = str(caught.value)
    assert message.startswith(f"{path}:{line}:"), message
    for word in words:
        assert word in message, message
    assert "\n" not in message


def test_command_line_overrides(tmp_path: Path) -> None:
    settings = Settings().with_overrides({"dss.switch_margin": 4, "align.rate_hz": 5})
    assert settings.dss.switch_margin == 4.0 and settings.align.rate_hz == 5.0
    assert parse_assignment("dss.mode=reset") == ("dss.mode", "reset")
    assert parse_assignment("dss.entry_margins={ Stop = 2.0 }") == ("dss.entry_margins", {"Stop": 2.0})
    with pytest.raises(SettingsError, match="unknown setting"):
        Settings().with_overrides({"nope.x": 1})


def test_cli_rejects_bad_values_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    drive = RECORDINGS / "short_city.mcap"
    out = tmp_path / "x.rrd"
    for options in (["--rate", "inf"], ["--rate", "1e7"], ["--window", "1e12"], ["--set", "dss.x=1"]):
        try:
            code = main([str(drive), "-o", str(out), "-q", *options])
        except SystemExit as stop:  # argparse's own checks (--rate inf) exit 2 themselves
            code = int(stop.code or 0)
        err = capsys.readouterr().err
        assert code == 2, (options, err)
        assert len([line for line in err.splitlines() if line.startswith("replay: error:")]) == 1, err
        assert "Traceback" not in err
        assert not out.exists()
    config = tmp_path / "bad.toml"
    config.write_text("[css]\ngps_sigm = 2\n")
    assert main([str(drive), "-o", str(out), "-q", "--config", str(config)]) == 2
    assert f"{config}:2: unknown key 'gps_sigm'" in capsys.readouterr().err


def test_provenance_and_recording_ids(tmp_path: Path) -> None:
    from rrd_helpers import read_recording

    from replay import entities as ep
    from replay.provenance import file_sha256
    from replay.setup import build_setup, shipped_models_path

    first = build_setup()
    other = build_setup(settings=Settings().with_overrides({"dss.switch_margin": 2.0}))
    assert first.provenance is not None and other.provenance is not None
    assert first.provenance.sha256_of("models") == file_sha256(shipped_models_path())
    assert first.provenance.recording_id("a.mcap") != other.provenance.recording_id("a.mcap")
    assert first.provenance.recording_id("a.mcap") != first.provenance.recording_id("b.mcap")
    out = tmp_path / "short_city.rrd"
    drive = RECORDINGS / "short_city.mcap"
    assert main([str(drive), "-o", str(out), "-q", "--set", "dss.switch_margin=2"]) == 0
    text = read_recording(out)[ep.PROVENANCE].static[0]["TextDocument:text"][0]
    assert file_sha256(shipped_models_path()) in text
    assert "switch_margin = 2.0" in text and not math.isnan(Settings().dss.switch_margin)
