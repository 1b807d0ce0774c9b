"""jamscope.check() runs the claims the CLI's `check` runs, by the same
library code: row for row the same claim, source, sizes, count tried,
verdict and counterexamples as the table `jamscope check` prints."""

import pytest

import jamscope


def cli_line(r):
    """A row as check's table prints it, from the dict's fields."""
    line = f"{r['claim']:<53} {r['source']:<22} {r['sizes']:<20} {r['tried']:>10}  {r['verdict']}"
    if r["example"] is not None:
        line += f" ({r['example']})"
    elif r["note"] is not None:
        line += f" ({r['note']})"
    if r["clear"] is not None and r["clear"] != r["example"]:
        line += f" (clear: {r['clear']})"
    return line


@pytest.mark.parametrize("max_n,random", [(8, False), (6, True)])
def test_rows_are_the_clis(cli, max_n, random):
    args = ["check", "--max-n", max_n] + ([] if random else ["--no-random"])
    table = cli(*args).stdout.split("\n\n")[0].splitlines()[1:]
    rows = jamscope.check(max_n=max_n, random=random)
    assert len(rows) == len(table) == 51
    for row, line in zip(rows, table):
        assert cli_line(row) == line
    assert {r["verdict"] for r in rows} <= {"holds", "confirmed", "contradicted", "differs"}
    contradicted = [r for r in rows if r["verdict"] == "contradicted"]
    assert contradicted and all(r["smallest"]["bits"] for r in contradicted)
    readings = cli(*args).stdout.split("readings:\n")[1].splitlines()
    assert [f"  {r['claim']}: {r['reading']}" for r in rows if r["reading"]] == readings


def test_bad_sizes():
    with pytest.raises(ValueError, match="max_n: 27 is too large"):
        jamscope.check(max_n=27)
    with pytest.raises(ValueError, match="max_n: 0 is too small"):
        jamscope.check(max_n=0)


def test_report_is_the_clis(cli, tmp_path):
    """jamscope.report writes `jamscope report`'s PDF, byte for byte (the
    same library call), and returns check()'s rows."""
    rows = jamscope.report(tmp_path / "py.pdf", max_n=6, random=False)
    cli("report", "--max-n", 6, "--no-random", "-o", tmp_path / "cli.pdf")
    data = (tmp_path / "py.pdf").read_bytes()
    assert data.startswith(b"%PDF-") and len(data) > 50000
    assert data == (tmp_path / "cli.pdf").read_bytes()
    assert rows == jamscope.check(max_n=6, random=False)
    with pytest.raises(ValueError, match="report cannot write"):
        jamscope.report(tmp_path / "r.png", max_n=6)
    with pytest.raises(ValueError, match="max_n: 0 is too small"):
        jamscope.report(tmp_path / "r.pdf", max_n=0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cli.pdf", "py.pdf"]
