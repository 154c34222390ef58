"""The progress bar of ``ocl run``: one bar over every pass, elapsed time and time left, a line
per 10 % off a terminal. A fake stream and a fake clock: no sleeps, nothing timed."""

import io

import pytest

from ocl_sim.run.progress import Progress, format_duration


class Clock:
    """Seconds that move only when told."""

    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _bar(stream, clock=None):
    clock = clock or Clock()
    return Progress("case", True, stream=stream, clock=clock), clock


def test_durations():
    assert format_duration(0.4) == "0:00"
    assert format_duration(75.0) == "1:15"
    assert format_duration(3725.0) == "1:02:05"
    assert format_duration(float("nan")) == "--:--"


def test_nothing_in_the_first_second_nor_when_disabled():
    out = io.StringIO()
    bar, clock = _bar(out)
    clock.now += 0.5
    bar(0.3)
    assert out.getvalue() == ""
    quiet = io.StringIO()
    silent = Progress("case", False, stream=quiet, clock=clock)
    clock.now += 10.0
    silent(0.5)
    silent.start_pass(2)
    silent(0.5)
    silent.close()
    assert quiet.getvalue() == ""


def test_terminal_frames_show_elapsed_and_time_left():
    out = Terminal()
    bar, clock = _bar(out)
    clock.now += 10.0
    bar(0.25)
    frame = out.getvalue()
    assert frame.startswith("\r") and "\n" not in frame
    # 10 s for a quarter: 30 s left
    assert " 25%" in frame and "elapsed 0:10" in frame and "left 0:30" in frame
    assert "[" + "#" * 7 + "." * 23 + "]" in frame
    bar.close()
    assert out.getvalue().endswith("\n")


def test_a_corrected_pass_continues_the_bar_instead_of_restarting():
    out = Terminal()
    bar, clock = _bar(out)
    bar.start_pass(1)
    clock.now += 20.0
    bar(1.0)
    assert " 100%" in out.getvalue().split("\r")[-1]
    # the mean force missed: pass 2 starts; the bar counts two passes and sits at 50 %
    bar.start_pass(2)
    clock.now += 10.0
    bar(0.5)
    frame = out.getvalue().split("\r")[-1]
    assert "pass 2" in frame and " 75%" in frame
    # 30 s for three quarters of two passes: 10 s left
    assert "elapsed 0:30" in frame and "left 0:10" in frame
    assert bar.overall(0.0) == pytest.approx(0.5)


def test_a_shorter_frame_overwrites_the_longer_one_before_it():
    out = Terminal()
    bar, clock = _bar(out)
    clock.now += 3600.0
    bar(0.01)  # left: 99 h, a long frame
    long_frame = out.getvalue()
    bar(0.99)
    last = out.getvalue()[len(long_frame) :]
    assert len(last) >= len(long_frame)


def test_off_a_terminal_one_line_per_ten_percent():
    out = io.StringIO()  # isatty() is False
    bar, clock = _bar(out)
    clock.now += 2.0
    for i in range(101):
        clock.now += 0.1
        bar(i / 100)
    text = out.getvalue()
    assert "\r" not in text
    lines = text.splitlines()
    assert [int(line.split("%")[0].split()[-1]) for line in lines] == list(range(0, 101, 10))
    bar.close()
    assert out.getvalue() == text  # no extra newline after whole lines


def test_off_a_terminal_a_corrected_pass_says_so_and_goes_on_from_half():
    out = io.StringIO()
    bar, clock = _bar(out)
    bar.start_pass(1)
    clock.now += 2.0
    for i in range(0, 101, 5):
        bar(i / 100)
    first = len(out.getvalue().splitlines())
    bar.start_pass(2)
    for i in range(0, 101, 5):
        clock.now += 0.1
        bar(i / 100)
    lines = out.getvalue().splitlines()[first:]
    assert lines[0] == "case: pass 2 (mean force corrected)"
    pcts = [int(line.split("%")[0].split()[-1]) for line in lines[1:]]
    assert pcts == [60, 70, 80, 90, 100]


def test_a_prepass_takes_the_first_share_of_the_bar_and_it_never_goes_back():
    from ocl_sim.run.progress import PREPASS_SHARE

    bar, _ = _bar(io.StringIO())
    bar.start_pass(0)
    assert bar.overall(0.5) == pytest.approx(0.5 * PREPASS_SHARE)
    assert bar.text(0.5).startswith("case pre-pass [")
    bar.start_pass(1)
    assert bar.overall(0.0) == pytest.approx(PREPASS_SHARE)
    assert bar.overall(1.0) == pytest.approx(1.0)
    assert "pre-pass" not in bar.text(0.5)
    bar.start_pass(2)  # a corrected passage after all: the passes share the rest
    assert bar.overall(0.0) == pytest.approx(PREPASS_SHARE + 0.5 * (1.0 - PREPASS_SHARE))
