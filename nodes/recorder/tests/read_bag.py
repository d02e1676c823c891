"""Reads a rosbag2 MCAP bag with two independent readers and reports what they decoded.

Usage: read_bag.py BAG_DIR

- rosbags, strict: an empty type store; every type is registered only from the
  definitions embedded in the bag itself.
- mcap with mcap-ros2-support (Foxglove's decoder), straight from the .mcap file.

Prints one JSON object: message counts per topic from metadata.yaml, from rosbags and
from mcap, the first decoded message of every topic, and every episode result (rosbags'
view).
"""

import dataclasses
import json
import pathlib
import sys

import numpy as np
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore, get_types_from_msg


def plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if dataclasses.is_dataclass(value):
        names = [f.name for f in dataclasses.fields(value)]
        return {n: plain(getattr(value, n)) for n in names if not n.startswith("__") and not n.isupper()}
    if isinstance(value, np.generic):
        return value.item()
    return value


def main():
    bag = pathlib.Path(sys.argv[1])
    out = {"metadata": {}, "rosbags": {}, "mcap": {}, "first": {}, "types": {}, "results": []}
    with Reader(bag) as reader:
        store = get_typestore(Stores.EMPTY)
        types = {}
        for conn in reader.connections:
            types.update(get_types_from_msg(conn.msgdef.data, conn.msgtype))
            out["metadata"][conn.topic] = conn.msgcount
            out["types"][conn.topic] = conn.msgtype
        store.register(types)
        for conn, timestamp, raw in reader.messages():
            out["last_log_ns"] = max(out.get("last_log_ns", 0), timestamp)
            msg = store.deserialize_cdr(raw, conn.msgtype)
            out["rosbags"][conn.topic] = out["rosbags"].get(conn.topic, 0) + 1
            out["first"].setdefault(conn.topic, plain(msg))
            if conn.topic.endswith("/episode/result"):
                out["results"].append({"outcome": int(msg.outcome), "steps": int(msg.steps),
                                       "path": [[int(x), int(y)] for x, y in zip(msg.path_x, msg.path_y)]})
    mcap_file = next(bag.glob("*.mcap"))
    with open(mcap_file, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        out["profile"] = header.profile
        for _, channel, _, _ in reader.iter_decoded_messages():
            out["mcap"][channel.topic] = out["mcap"].get(channel.topic, 0) + 1
    print(json.dumps(out))


if __name__ == "__main__":
    main()
