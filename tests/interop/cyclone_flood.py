"""A hostile participant (Eclipse Cyclone DDS, Python binding) on the suite's domain.

Usage: cyclone_flood.py DOMAIN CORPUS_JSON REPORT_JSON [--rate N] [--seconds S] [--no-wait TOPIC]

CORPUS_JSON is a list of samples {topic, dds_type, qos, kind, payload (hex)} (the Rust
side writes it: tests/suite/support/hostile.rs). For every topic it makes a writer under
the contract's exact topic and DDS type name and QoS, so that DDS matches it to the
suite's readers, waits until each (but the --no-wait ones) has matched a reader, then
writes the payloads as they are
(truncated, random, lengths of 2^31: the bytes are never serialized here) round-robin at
up to N samples a second (default 10,000), until SIGTERM or S seconds. REPORT_JSON gets
how many of each topic and kind were written, and the rate reached.
"""

import argparse
import json
import os
import signal
import sys
import time
from collections import defaultdict
from dataclasses import dataclass

LOOPBACK = """<CycloneDDS><Domain id="any"><General>
<Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast>
</General><Discovery><Peers><Peer address="127.0.0.1"/></Peers>
<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
</Discovery></Domain></CycloneDDS>"""
os.environ.setdefault("CYCLONEDDS_URI", LOOPBACK)

from cyclonedds._clayer import ddspy_write  # noqa: E402
from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import make_idl_struct  # noqa: E402
from cyclonedds.idl.types import uint8  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("domain", type=int)
    ap.add_argument("corpus")
    ap.add_argument("report")
    ap.add_argument("--rate", type=float, default=10_000)
    ap.add_argument("--seconds", type=float, default=3600)
    ap.add_argument("--match-timeout", type=float, default=30)
    ap.add_argument("--no-wait", action="append", default=[],
                    help="a topic whose readers may come later (written to from the start)")
    a = ap.parse_args()

    corpus = json.load(open(a.corpus))
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))

    dp = DomainParticipant(a.domain)
    writers = {}
    for s in corpus:
        if s["topic"] in writers:
            continue
        # Only the type's name matters to matching; the bytes written bypass it.
        cls = make_idl_struct(s["dds_type"].replace("::", "_"), s["dds_type"], {"dummy": uint8})
        topic = Topic(dp, s["topic"], cls)
        # The contract's QoS (readers that ask for reliable or transient local match only
        # writers that offer it), keeping one sample: a write never waits for a reader.
        q = s["qos"]
        qos = Qos(
            Policy.Reliability.Reliable(duration(milliseconds=0)) if q["reliability"] == "reliable"
            else Policy.Reliability.BestEffort,
            Policy.Durability.TransientLocal if q["durability"] == "transient_local"
            else Policy.Durability.Volatile,
            Policy.History.KeepLast(1),
        )
        writers[s["topic"]] = DataWriter(dp, topic, qos=qos)

    deadline = time.monotonic() + a.match_timeout
    while True:
        unmatched = [t for t, w in writers.items()
                     if t not in a.no_wait and not w.get_matched_subscriptions()]
        if not unmatched:
            break
        if time.monotonic() > deadline or stop:
            print(f"no suite reader matched within {a.match_timeout} s on: {', '.join(unmatched)}",
                  file=sys.stderr)
            sys.exit(2)
        time.sleep(0.05)
    print(f"flood: every one of {len(writers)} topics matched; writing", flush=True)

    samples = [(writers[s["topic"]]._ref, bytes.fromhex(s["payload"]), s["topic"], s["kind"])
               for s in corpus]
    sent = defaultdict(int)
    refused = defaultdict(int)
    start = time.monotonic()
    end = start + a.seconds
    n = 0
    while not stop and time.monotonic() < end:
        # Paced in batches of a millisecond's worth.
        due = (time.monotonic() - start) * a.rate
        while n < due:
            ref, payload, topic, kind = samples[n % len(samples)]
            if ddspy_write(ref, payload) < 0:
                refused[f"{topic} {kind}"] += 1
            else:
                sent[f"{topic} {kind}"] += 1
            n += 1
        time.sleep(0.001)
    secs = time.monotonic() - start
    report = {
        "seconds": secs,
        "written": sum(sent.values()),
        "rate": sum(sent.values()) / secs if secs > 0 else 0,
        "sent": dict(sent),
        "refused_by_cyclone": dict(refused),
    }
    with open(a.report, "w") as f:
        json.dump(report, f, indent=1, sort_keys=True)
    print(f"flood: {report['written']} samples in {secs:.1f} s ({report['rate']:.0f}/s)", flush=True)


if __name__ == "__main__":
    main()
