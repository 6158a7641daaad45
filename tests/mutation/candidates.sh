#!/usr/bin/env bash
# Lists the candidates for mutants: every line of src/ that turns an enclosure into a yes or a no
# (a sign predicate of interval/sign.hpp, certain_sign, zero_in, contains, or a bare comparison of an
# enclosure's end), each with the mutants of mutants.txt whose text lies on that line, or "n/v" where
# not_verdicts.txt says why the line turns no enclosure into a verdict or an acceptance.  Lines with
# neither are marked '-' (each needs a mutant or a reason); the summary counts all three, and a mutant
# whose text does not occur exactly once in its file is reported.  Fast (grep only):
#   bash tests/mutation/candidates.sh [--uncovered]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
uncovered_only=false
[ "${1:-}" = "--uncovered" ] && uncovered_only=true
cd "$top"
python3 - "$uncovered_only" <<'EOF'
import re, sys, pathlib
only_uncovered = sys.argv[1] == "true"
mutants = []
for line in pathlib.Path("tests/mutation/mutants.txt").read_text().splitlines():
    if not line.strip() or line.startswith("#"):
        continue
    f = [x.replace("\x1e", "|") for x in line.replace("\\|", "\x1e").split(" | ")]
    mutants.append((f[0].strip(), f[1].strip(), f[2]))
reasons = []
for line in pathlib.Path("tests/mutation/not_verdicts.txt").read_text().splitlines():
    if not line.strip() or line.startswith("#"):
        continue
    f = [x.replace("\x1e", "|") for x in line.replace("\\|", "\x1e").split(" | ")]
    reasons.append((f[0].strip(), f[1].strip()))
pattern = re.compile(r"\b(certainly_\w+|possibly_\w+|certain_sign|inside_interior|zero_in|contains)\s*\(|"
                     r"\.(lower|upper)\(\)\s*[<>]=?\s*[-\w(]")
total = covered = explained = 0
used = set()
for path in sorted(pathlib.Path("src").rglob("*")):
    if path.suffix not in (".hpp", ".cpp") or path.as_posix() == "src/interval/sign.hpp":
        continue
    text = path.read_text()
    for number, line in enumerate(text.splitlines(), 1):
        code = line.split("//")[0]
        if not pattern.search(code):
            continue
        total += 1
        ids = [m[0] for m in mutants if m[1] == path.as_posix() and
               (m[2].strip() in line or (line.strip() and line.strip() in m[2]))]
        hits = [r for r in reasons if r[0] == path.as_posix() and r[1] in line]
        used.update(hits)
        why = not ids and bool(hits)
        covered += bool(ids)
        explained += why
        if (ids or why) and only_uncovered:
            continue
        print(f"{path}:{number}: {','.join(ids) or ('n/v' if why else '-')}: {line.strip()}")
for m in mutants:  # a mutant whose text no longer occurs exactly once would test nothing (run.sh: not applied)
    n = pathlib.Path(m[1]).read_text().count(m[2]) if pathlib.Path(m[1]).is_file() else 0
    if n != 1:
        print(f"mutants.txt: the text of {m[0]} occurs {n} times in {m[1]}")
for r in reasons:
    if r not in used:
        print(f"not_verdicts.txt: no candidate line of {r[0]} reads: {r[1]}")
print(f"{total} candidate lines: {covered} with a mutant, {explained} explained in not_verdicts.txt, {total - covered - explained} with neither")
EOF
