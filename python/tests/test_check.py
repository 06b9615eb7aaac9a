"""The independent checker and the audit, from Python."""
import re

import pytest

import psp


def test_a_certified_tree_verifies(vtree, random3):
    assert vtree.certificate and vtree.uncertified == 0
    r = psp.check(vtree)
    assert r.verified and not r.malformed and r.message.startswith("VERIFIED") and bool(r)
    assert r.nodes >= vtree.stats["nodes"] and r.leaves > 0  # counts of the tree it derives (untrimmed)
    again = psp.check(random3, vtree.text(), vtree.certificate)
    assert again.verified and again.message == r.message


def mutations(text):
    """Meaning-changing edits of a V tree's text: a leaf's visible polygon,
    a split's line, the window."""
    lines = text.split("\n")
    leaf = next(i for i, l in enumerate(lines) if re.match(r"l \d+ \w \d+ \d+:[+-]$", l))
    k = lines[leaf].rsplit(" ", 1)
    seen = int(k[1][:-2])
    yield "\n".join(lines[:leaf] + [k[0] + " " + str((seen + 1) % 3) + k[1][-2:]] + lines[leaf + 1:])
    split = next(i for i, l in enumerate(lines) if l.startswith("i 0 "))
    f = lines[split].split()
    f[2] = str((int(f[2]) + 1) % 9)
    yield "\n".join(lines[:split] + [" ".join(f)] + lines[split + 1:])
    yield text.replace("window 0 0 64 64 -16", "window 0 0 64 63 -16", 1)


def test_mutated_trees_are_rejected(vtree, random3):
    text = vtree.text()
    count = 0
    for bad in mutations(text):
        assert bad != text
        r = psp.check(random3, bad, vtree.certificate)
        assert not r.verified, r.message
        assert r.message.startswith("REJECTED") or r.malformed
        count += 1
    assert count == 3


def test_a_malformed_text_is_reported():
    scene = psp.Scene.from_off("OFF\n3 1\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n")
    r = psp.check(scene, "PSPTREE 1.0\nnonsense\n", "")
    assert r.malformed and not r.verified
    with pytest.raises(psp.InputError, match=r"tree:2:") as e:
        psp.audit(scene, "PSPTREE 1.0\nnonsense\n")
    assert e.value.line == 2
    with pytest.raises(TypeError):
        psp.check(scene)


def test_audit_of_exact_and_tampered_trees(random3, window3):
    tree = psp.build(random3, window3, trim="cg")
    assert psp.audit(random3, tree.text()) == []
    assert psp.audit(random3, tree) == []
    # A leaf that claims no polygon where the exact tree's stabs one.
    text = tree.text()
    tampered = re.sub(r"^(l \d+ [enu]) 1 \d+:[+-]$", r"\1 0", text, count=1, flags=re.M)
    assert tampered != text
    issues = psp.audit(random3, tampered)
    assert len(issues) == 1 and issues[0].kind == "wrong-label"
    assert isinstance(issues[0], psp.AuditIssue) and issues[0].path and issues[0].detail
