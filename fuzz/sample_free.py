#!/usr/bin/env python3
"""Copies the fuzzer inputs that carry no Khronos sample content, so they may be committed.

    fuzz/sample_free.py SAMPLES_DIR OUT_DIR INPUT_DIR...

An input is kept when it is at most 32 KB and shares no 64-byte run with any file under
SAMPLES_DIR (../shared/gltf-samples). The samples' licences differ and they stay outside the
repository; the glTF seeds are built from them (make_seeds.py), so most of a working corpus
still holds some of their bytes.

How a 64-byte run is found without comparing every pair: any run of 64 bytes shared with a
sample file covers one whole 32-byte block of that file at an offset that is a multiple of 32.
So the samples' aligned blocks are indexed (up to 8 places each) and every 32-byte window of an
input is looked up; a hit is extended both ways against that place in the sample, and 64 bytes
or more in all leave the input out. Blocks of one repeated byte (padding, zeros) are not
indexed: a run of them is not sample content.
"""
import os
import shutil
import sys

BLOCK = 32
MAX_INPUT = 32 * 1024


RUN = 64
PLACES = 8


def sample_index(samples_dir):
    """(the sample files' bytes, {aligned block: [(file number, offset), ...]})."""
    files, places = [], {}
    for root, _, names in os.walk(samples_dir):
        for name in sorted(names):
            with open(os.path.join(root, name), "rb") as f:
                data = f.read()
            number = len(files)
            files.append(data)
            for at in range(0, len(data) - BLOCK + 1, BLOCK):
                block = data[at : at + BLOCK]
                if block.count(block[0]) == BLOCK:
                    continue
                where = places.setdefault(block, [])
                if len(where) < PLACES:
                    where.append((number, at))
    return files, places


def shared_run(data, at, sample, place):
    """Length of the common run through data[at:at+BLOCK] == sample[place:place+BLOCK]."""
    left = 0
    while at - left > 0 and place - left > 0 and data[at - left - 1] == sample[place - left - 1]:
        left += 1
    right = BLOCK
    while at + right < len(data) and place + right < len(sample) and data[at + right] == sample[place + right]:
        right += 1
    return left + right


def carries_sample(data, index):
    files, places = index
    for at in range(len(data) - BLOCK + 1):
        for number, place in places.get(data[at : at + BLOCK], ()):
            if shared_run(data, at, files[number], place) >= RUN:
                return True
    return False


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    samples_dir, out_dir, inputs = sys.argv[1], sys.argv[2], sys.argv[3:]
    index = sample_index(samples_dir)
    os.makedirs(out_dir, exist_ok=True)
    kept = too_big = sample = 0
    for folder in inputs:
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            if not os.path.isfile(path):
                continue
            if os.path.getsize(path) > MAX_INPUT:
                too_big += 1
                continue
            with open(path, "rb") as f:
                data = f.read()
            if carries_sample(data, index):
                sample += 1
                continue
            shutil.copyfile(path, os.path.join(out_dir, name))
            kept += 1
    print(f"kept {kept}; left out {sample} with sample content, {too_big} over {MAX_INPUT} bytes")


if __name__ == "__main__":
    main()
