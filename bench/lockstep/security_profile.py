"""Tables of bench/lockstep/profile-security: per-step call counts (perf stat) and where
the CPU time per step goes (perf record --call-graph dwarf, perf script output).

Usage: security_profile.py DIR STEPS FREQUENCY_HZ PROBE_GROUP
DIR holds stat-{plain,secured}.SERVICE (perf stat -x,) and rec-{plain,secured}.SERVICE.txt
(perf script -F comm,tid,time,ip,sym,dso).
"""
import collections
import re
import sys

SERVICES = ("plant", "disturbance", "controller")
PLUGIN = "libdds_security_crypto.so"
# What the builtin crypto plugin calls OpenSSL for, by the exported function it called.
PLUGIN_CALLS = (
    ("session key derivation (HMAC-SHA256, each received sample)", {"HMAC"}),
    ("cipher context set-up and release (each sample)",
     {"EVP_CIPHER_CTX_new", "EVP_CipherInit_ex", "EVP_EncryptInit_ex", "EVP_DecryptInit_ex",
      "EVP_CIPHER_CTX_free", "EVP_CIPHER_CTX_reset"}),
    ("AES-GCM on the payload bytes and the tag",
     {"EVP_EncryptUpdate", "EVP_DecryptUpdate", "EVP_EncryptFinal_ex", "EVP_DecryptFinal_ex",
      "EVP_CIPHER_CTX_ctrl"}),
)
PLUGIN_OWN = "the plugin's own code, its allocations and copies"
# Everything else, by the library the sample was taken in.
REST = (("rest: kernel (sockets, wake-ups)", "[kernel"), ("rest: Cyclone DDS (libddsc)", "libddsc"),
        ("rest: libc (allocation, locks, copies)", "libc."))
REST_OTHER = "rest: trustfly and other libraries"
# Start-up and shutdown (and the authentication handshakes, on the fsm and dq.builtins
# threads) are not per-step costs.
SETUP_FUNCTIONS = {"dds_create_participant", "dds_create_topic", "dds_create_writer", "dds_create_reader",
                   "dds_delete", "exit", "_dl_start_user", "_dl_relocate_object"}
SETUP_THREADS = {"fsm", "dq.builtins", "gc"}
FRAME = re.compile(r"\s*[0-9a-f]+\s+(.*)\s+\((.*)\)\s*$")


def perf_samples(path):
    """Yields (thread name, [(function, library), ...] leaf first) per sample."""
    comm, frames = None, []
    with open(path, errors="replace") as f:
        for line in f:
            if not line.strip():
                if comm is not None:
                    yield comm, frames
                comm, frames = None, []
            elif not line[0].isspace():
                comm, frames = line.split()[0], []
            else:
                m = FRAME.match(line)
                if m:
                    frames.append((m.group(1).split("+0x")[0], m.group(2).rsplit("/", 1)[-1]))
    if comm is not None:
        yield comm, frames


def category(comm, frames):
    names = {fn for fn, _ in frames}
    if comm in SETUP_THREADS or names & SETUP_FUNCTIONS or any("Participant::Participant" in n for n in names):
        return None
    inside = [i for i, (_, lib) in enumerate(frames) if lib == PLUGIN]
    if not inside:
        leaf = next((lib for _, lib in frames if lib != "inlined"), "")
        for label, prefix in REST:
            if leaf.startswith(prefix):
                return label
        return REST_OTHER
    first = inside[0]
    callee = frames[first - 1][0] if first > 0 else ""
    for label, functions in PLUGIN_CALLS:
        if callee in functions:
            return label
    return PLUGIN_OWN


def profile(path):
    """Samples per category of one perf script output, start-up left out."""
    return collections.Counter(c for c in (category(*s) for s in perf_samples(path)) if c is not None)


def stat_counts(path):
    counts = {}
    with open(path) as f:
        for line in f:
            fields = line.strip().split(",")
            if len(fields) > 2 and fields[0].replace(".", "").isdigit():
                counts[fields[2]] = float(fields[0])
    return counts


def main():
    directory, steps, frequency, group = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
    us_per_step = lambda n: n / frequency / steps * 1e6
    events = (
        (f"{group}:HMAC", "HMAC (session keys)"),
        (f"{group}:EVP_CIPHER_CTX_new", "cipher contexts"),
        (f"{group}:EVP_EncryptUpdate", "payloads encrypted"),
        (f"{group}:EVP_DecryptUpdate", "payloads decrypted"),
        ("syscalls:sys_enter_sendmsg", "sendmsg"),
        ("syscalls:sys_enter_recvmsg", "recvmsg"),
        ("context-switches", "context switches"),
    )
    print("\ncalls per step (perf stat; uprobes on libcrypto)")
    print(f"{'':22s}" + "".join(f"{s + ' ' + k:>22s}" for s in SERVICES for k in ("plain", "secured")))
    stats = {(s, k): stat_counts(f"{directory}/stat-{k}.{s}") for s in SERVICES for k in ("plain", "secured")}
    for event, label in events:
        row = "".join(f"{stats[s, k].get(event, 0) / steps:22.2f}" for s in SERVICES for k in ("plain", "secured"))
        print(f"{label:22s}{row}")

    print("\nCPU time per step, us (perf record --call-graph dwarf; start-up left out)")
    labels = [label for label, _ in PLUGIN_CALLS] + [PLUGIN_OWN] + [label for label, _ in REST] + [REST_OTHER]
    in_plugin = labels[:len(PLUGIN_CALLS) + 1]
    profiles = {(s, k): profile(f"{directory}/rec-{k}.{s}.txt") for s in SERVICES for k in ("plain", "secured")}
    header = "".join(f"{s:>13s}" for s in SERVICES) + f"{'all three':>13s}"
    print(f"{'':62s}{header}")
    for kind in ("secured", "plain"):
        print(kind)
        for label in labels:
            if kind == "plain" and label in in_plugin:
                continue
            values = [us_per_step(profiles[s, kind][label]) for s in SERVICES]
            print(f"  {label:60s}" + "".join(f"{v:13.1f}" for v in values + [sum(values)]))
    for kind in ("secured", "plain"):
        values = [us_per_step(sum(profiles[s, kind].values())) for s in SERVICES]
        print(f"{kind + ', total':62s}" + "".join(f"{v:13.1f}" for v in values + [sum(values)]))
    plugin = [us_per_step(sum(profiles[s, "secured"][l] for l in in_plugin)) for s in SERVICES]
    diff = [us_per_step(sum(profiles[s, "secured"].values()) - sum(profiles[s, "plain"].values())) for s in SERVICES]
    print(f"{'secured - plain':62s}" + "".join(f"{v:13.1f}" for v in diff + [sum(diff)]))
    print(f"{'  of it in the crypto plugin':62s}" + "".join(f"{v:13.1f}" for v in plugin + [sum(plugin)]))


if __name__ == "__main__":
    main()
