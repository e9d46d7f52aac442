"""sidestep.render() draws through the command's code: the same bytes as `sidestep
render`, and bad requests refused with a ValueError that names the argument."""
import shutil
import subprocess

import pytest

import sidestep
from conftest import cli, scenario_path

BLOCKING = scenario_path("blocking")


@pytest.mark.parametrize("kwargs,args", [
    (dict(compare=True), ["--compare"]),
    (dict(figure=True, compare=True), ["--figure", "--compare"]),
    (dict(time=6.0, opinion=False), ["--time", 6, "--no-opinion"]),
])
def test_a_png_equals_the_cli_png(kwargs, args, tmp):
    cli("render", BLOCKING, "--width", 400, "--height", 240, "--out", tmp / "cli.png", *args)
    frames = sidestep.render(sidestep.load(BLOCKING), tmp / "py.png", width=400, height=240, **kwargs)
    assert frames == 1
    assert (tmp / "py.png").read_bytes() == (tmp / "cli.png").read_bytes()


def test_frames_of_a_folder_equal_the_cli_frames(tmp):
    common = dict(width=160, height=100, fps=2, speed=10)
    cli("render", BLOCKING, "--width", 160, "--height", 100, "--fps", 2, "--speed", 10, "--out", tmp / "cli")
    frames = sidestep.render(sidestep.load(BLOCKING), tmp / "py", **common)
    names = sorted(p.name for p in (tmp / "cli").iterdir())
    assert frames == len(names) and sorted(p.name for p in (tmp / "py").iterdir()) == names
    for name in names:
        assert (tmp / "py" / name).read_bytes() == (tmp / "cli" / name).read_bytes(), name


@pytest.mark.skipif(shutil.which("ffprobe") is None, reason="no ffprobe")
def test_an_mp4_has_every_frame(tmp):
    video = tmp / "compare.mp4"
    frames = sidestep.render(sidestep.load(BLOCKING), video, compare=True, width=320, height=180, speed=4)
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                            "-show_entries", "stream=codec_name,nb_read_frames", "-of", "csv=p=0", video],
                           capture_output=True, text=True, check=True).stdout.strip()
    assert probe == f"h264,{frames}"


@pytest.mark.parametrize("kwargs,part", [
    (dict(path="x.avi"), "unknown extension"),
    (dict(width=0), "width"),
    (dict(width=641, path="x.mp4"), "even"),
    (dict(fps=0.0, path="x.mp4"), "fps"),
    (dict(figure=True, path="x.mp4"), "figure writes a .png"),
    (dict(ghost=True, compare=True), "ghost draws one panel"),
    (dict(select=2), "select: the scenario has 2 aircraft"),
    (dict(path="missing/dir/x.png"), "cannot write"),
    (dict(path="x.mp4", fps=240.0, speed=0.001), r"out: .* pixels .*more than the limit"),
    (dict(time=1000.0), "time 1000: past the end of the run, which lasts"),
])
def test_bad_requests_raise_and_leave_nothing(kwargs, part, tmp):
    path = tmp / kwargs.pop("path", "x.png")
    with pytest.raises(ValueError, match=part):
        sidestep.render(sidestep.load(BLOCKING), path, **kwargs)
    assert list(tmp.iterdir()) == []
