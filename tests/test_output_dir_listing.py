"""pontoon.io.output_dir.check's refusal of a folder pontoon did not write names the first three
of its entries in sorted order, with ", ..." only when there are more than three; a leftover
staging folder of an interrupted run counts as no entry; an earlier run's marker may accept
several digests of a file (written before the renames, docstring).

The degenerate data this replaces: the refusal tests used folders of one or two files and read
only the rule's start, so the count, the order and the ellipsis could change unseen."""
from __future__ import annotations

import json

import pytest

from pontoon.errors import ValidationError
from pontoon.io.output_dir import MARKER, check, replace_contents

RULE = ("{shown} and no .pontoon-output.json); give a new or empty folder: nothing of yours is "
        "ever deleted or overwritten")


def _refusal(folder) -> str:
    with pytest.raises(ValidationError) as err:
        check(folder)
    return str(err.value)


@pytest.mark.parametrize("names, shown", [
    (["b.txt"], "b.txt"),
    (["c", "a", "b"], "a, b, c"),
    (["d", "c", "a", "b"], "a, b, c, ..."),
])
def test_a_foreign_folder_is_named_by_its_first_three_entries(tmp_path, names, shown):
    for name in names:
        (tmp_path / name).write_text("mine")
    err = _refusal(tmp_path)
    assert err.endswith(f"is a non-empty folder that pontoon did not write (it holds "
                        + RULE.format(shown=shown)), err
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(names)


def test_a_leftover_staging_folder_is_no_entry_and_a_listed_digest_of_several_opens(tmp_path):
    (tmp_path / ".pontoon-staging-abc123").mkdir()
    assert check(tmp_path) == {}
    out = tmp_path / "out"
    replace_contents(out, {"a.txt": b"one"})
    # an interrupted run's marker accepts the old and the new contents of a.txt
    marker = json.loads((out / MARKER).read_text())
    marker["files"]["a.txt"] = ["0" * 64, marker["files"]["a.txt"][0]]
    (out / MARKER).write_text(json.dumps(marker))
    assert check(out) == {"a.txt": marker["files"]["a.txt"]}
    (out / "a.txt").write_text("edited")
    assert "a.txt was changed since pontoon wrote it" in _refusal(out)


@pytest.mark.parametrize("name", ["/etc/passwd", "/", "", "a/../b", ".."])
def test_a_marker_listing_a_path_outside_the_folder_is_refused_by_name(tmp_path, name):
    """output_dir._safe_relative, each rule on its own: an absolute path (the one whose parts
    hold no '..'), an empty name, a '..' or '.' part; the refusal names the marker and the entry,
    and the folder is left as it was."""
    import json

    from pontoon.errors import ValidationError
    from pontoon.io.output_dir import MARKER, check
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / MARKER).write_text(json.dumps({"writer": "pontoon", "files": {name: "x"}}))
    with pytest.raises(ValidationError) as err:
        check(folder)
    assert str(err.value) == (f"--out = '{folder / MARKER}': lists {name!r}, which is not a "
                              "file inside the folder (the marker was not written by pontoon)")
    assert sorted(p.name for p in folder.iterdir()) == [MARKER]
