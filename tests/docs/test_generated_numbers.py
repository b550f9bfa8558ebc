"""The README and the docs' front pages quote physics numbers only inside generated blocks.

A block is what ``suspension claim`` writes between two equal ``<!-- ... -->`` lines (and
tests/unit/test_paper_claim.py, test_contact_claim.py and test_comfort_claim.py hold each
equal to its study's table); code blocks are run by the tutorial tests. Anything else
with a unit is a hand copy that can drift, unless it is the paper's own number or not
physics (listed here with why).
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = ["README.md", "docs/index.md", "docs/getting-started.md"]
#: Numbers outside blocks that are not our results: the paper's claims and a speed ratio.
ALLOWED = ("−13 % / −7 %", "7 % lower", "about 20 % slower")
_NUMBER = re.compile(r"\d+(\.\d+)? ?(%|mm|m/s|N\b|kg|Hz)")


def outside_blocks(text: str) -> str:
    """``text`` without the generated blocks and the code blocks."""
    text = re.sub(r"(<!-- [^>]*? -->)\n.*?\1", "", text, flags=re.S)
    return re.sub(r"```.*?```", "", text, flags=re.S)


@pytest.mark.parametrize("page", PAGES)
def test_no_hand_copied_physics_numbers(page):
    text = outside_blocks((ROOT / page).read_text(encoding="utf-8"))
    for allowed in ALLOWED:
        text = text.replace(allowed, "")
    found = [m.group(0) for m in _NUMBER.finditer(text)]
    assert not found, f"{page}: numbers outside a generated block: {found}"


def test_the_filter_sees_a_number_outside_and_not_inside():
    marker = "<!-- x -->"
    assert "12.5 mm" in outside_blocks("a 12.5 mm b")
    assert "12.5 mm" not in outside_blocks(f"a\n{marker}\n12.5 mm\n{marker}\nb")
