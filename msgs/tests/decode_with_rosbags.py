"""Decodes CDR payloads with rosbags, knowing nothing but the .msg files.

Usage: decode_with_rosbags.py MSGS_DIR SAMPLES_DIR

MSGS_DIR holds <pkg>/msg/<Type>.msg (the suite's own and the standard ones); every
definition is registered into an empty type store. SAMPLES_DIR holds N.type (a
pkg/msg/Type name) and N.cdr (a serialized payload); each decoded message is printed
as one JSON line {"n": N, "type": ..., "value": {...}}.
"""

import dataclasses
import json
import pathlib
import sys

import numpy as np
from rosbags.typesys import Stores, get_typestore, get_types_from_msg


def plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if dataclasses.is_dataclass(value):
        # ROS field names are lower case; constants are upper case.
        names = [f.name for f in dataclasses.fields(value)]
        return {n: plain(getattr(value, n)) for n in names if not n.startswith("__") and not n.isupper()}
    if isinstance(value, np.generic):
        return value.item()
    return value


def main():
    msgs_dir, samples_dir = map(pathlib.Path, sys.argv[1:3])
    store = get_typestore(Stores.EMPTY)
    types = {}
    for path in sorted(msgs_dir.glob("**/msg/*.msg")):
        name = f"{path.parent.parent.name}/msg/{path.stem}"
        types.update(get_types_from_msg(path.read_text(), name))
    store.register(types)
    for type_file in sorted(samples_dir.glob("*.type"), key=lambda p: int(p.stem)):
        type_name = type_file.read_text().strip()
        payload = type_file.with_suffix(".cdr").read_bytes()
        msg = store.deserialize_cdr(payload, type_name)
        # Re-serialising must give the same bytes: nothing was skipped or misread.
        again = bytes(store.serialize_cdr(msg, type_name))
        if again != payload:
            raise SystemExit(f"{type_file.stem} {type_name}: re-serialised bytes differ")
        print(json.dumps({"n": int(type_file.stem), "type": type_name, "value": plain(msg)}))


if __name__ == "__main__":
    main()
