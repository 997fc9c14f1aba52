#!/usr/bin/python3
"""Writes the dpkg status of a fresh Debian system to STATUS_OUT: the packages
of a minimal installation (debootstrap --variant=minbase: every Essential and
Priority: required package, and what they depend on), as this machine's own
dpkg status records them. `apt-get install --simulate -o
Dir::State::status=STATUS_OUT ./wiper_*.deb` then resolves the package as on
a fresh machine of the same release: every other dependency must come from
the archive.

    fresh_debian_status.py [HOST_STATUS] STATUS_OUT
"""
import re
import sys


def parse(text):
    packages = {}
    for stanza in text.strip().split("\n\n"):
        name = re.search(r"^Package: (\S+)$", stanza, re.M)
        status = re.search(r"^Status: .* installed$", stanza, re.M)
        if name and status:
            packages[name.group(1)] = stanza
    return packages


def field(stanza, key):
    match = re.search(rf"^{key}: (.*(?:\n .*)*)$", stanza, re.M)
    return match.group(1).replace("\n", " ") if match else ""


def alternatives(relation):
    """Each dependency of a Depends field as its list of package names."""
    for clause in filter(None, (c.strip() for c in relation.split(","))):
        yield [re.match(r"[^\s(:]+", a.strip()).group(0) for a in clause.split("|")]


def main(argv):
    host_status, out = (argv[1], argv[2]) if len(argv) == 3 else ("/var/lib/dpkg/status", argv[1])
    with open(host_status, encoding="utf-8") as f:
        packages = parse(f.read())
    provided = {}
    for name, stanza in packages.items():
        for names in alternatives(field(stanza, "Provides")):
            provided.setdefault(names[0], name)
    fresh = [n for n, s in packages.items()
             if re.search(r"^(Essential: yes|Priority: required)$", s, re.M)]
    keep = set(fresh)
    while fresh:
        stanza = packages[fresh.pop()]
        for names in alternatives(field(stanza, "Pre-Depends") + "," + field(stanza, "Depends")):
            present = [provided.get(n, n) for n in names if provided.get(n, n) in packages]
            if present and not any(p in keep for p in present):
                keep.add(present[0])
                fresh.append(present[0])
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n\n".join(packages[n] for n in sorted(keep)) + "\n")
    print(f"{len(keep)} of {len(packages)} installed packages")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
