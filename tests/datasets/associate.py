#!/usr/bin/env python3
# The TUM RGB-D benchmark's associate.py rule (Sturm et al.), restated with the standard library only:
# the independent reference the TUM reader's association is tested against.
# Usage: associate.py FIRST SECOND [max_difference] [offset]; prints "a_text b_text" per match.
import sys


def read_file_list(filename):
    with open(filename) as f:
        data = f.read()
    lines = data.replace(",", " ").replace("\t", " ").split("\n")
    rows = [[v.strip() for v in line.split(" ") if v.strip() != ""] for line in lines if len(line) > 0 and line[0] != "#"]
    return {float(r[0]): r[0] for r in rows if len(r) > 1}


def associate(first, second, offset, max_difference):
    first_keys = list(first.keys())
    second_keys = list(second.keys())
    potential = [(abs(a - (b + offset)), a, b) for a in first_keys for b in second_keys
                 if abs(a - (b + offset)) < max_difference]
    potential.sort()
    matches = []
    for diff, a, b in potential:
        if a in first_keys and b in second_keys:
            first_keys.remove(a)
            second_keys.remove(b)
            matches.append((a, b))
    matches.sort()
    return matches


if __name__ == "__main__":
    first = read_file_list(sys.argv[1])
    second = read_file_list(sys.argv[2])
    max_difference = float(sys.argv[3]) if len(sys.argv) > 3 else 0.02
    offset = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
    for a, b in associate(first, second, offset, max_difference):
        print(first[a], second[b])
