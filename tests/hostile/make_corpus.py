#!/usr/bin/env python3
"""Writes the hostile-input corpus (issue 14) that ctest runs through the real sticky:

  scenarios/reject/*.yaml   `sticky run` must exit 2 with "file:line: field: what"
  scenarios/run/*.yaml      odd but valid: `sticky run` finishes within its budgets
  recordings/reject/*.osc   `sticky replay --app monitor` must exit 2 naming the line
  recordings/replay/*.osc   `sticky replay --app monitor` replays (exit 0)

The files are committed; rerun this script after changing it (it rewrites them all).
"""
import os
import random
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
H = "name: c\napp: cloth\n"
OK = "success:\n  - {measure: finite, min: 1}\n"
CLOTH = "scene:\n  cloths:\n    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}\n"
T = "name: t\napp: teleop\nscene:\n  robot: true\n  table: true\n"

reject = {}


def rj(name, text):
    reject[name] = text


# ---- types and ranges of top-level fields ----
for k, v in [("time_limit", "[1]"), ("time_limit", "{a: 1}"), ("time_limit", "soon"), ("time_limit", "-1"),
             ("time_limit", "36000"), ("time_limit", "1e400"), ("time_limit", ".nan"), ("seed", "1.5"),
             ("seed", "-1"), ("seed", "abc"), ("seed", "99999999999999999999999"), ("pad_rate_hz", "0"),
             ("pad_rate_hz", "1e9"), ("description", "[1, 2]"), ("random", "[1, 2]"), ("random", "{a: 1}"),
             ("random", "{a: [2, 1]}"), ("random", "{a: [x, 1]}"), ("random", "{a: [1, .inf]}"), ("scene", "3"),
             ("scene", "[]"), ("camera", "{distance: 1e300}"), ("camera", "{elevation: 100}"),
             ("camera", "{lookat: [1e300, 0, 0]}"), ("colour", "red")]:
    rj(f"top_{k}_{len(reject)}", H + f"{k}: {v}\n" + OK)
rj("app_number", "name: c\napp: 3\n" + OK)
rj("app_list", "name: c\napp: [cloth]\n" + OK)
rj("name_list", "name: [x]\napp: cloth\n" + OK)
rj("name_map", "name: {a: b}\napp: cloth\n" + OK)
rj("name_escape", 'name: "\\e]0;pwned\\a\\e[2J"\napp: cloth\n' + OK)
rj("name_newline", 'name: "two\\nlines"\napp: cloth\n' + OK)
rj("name_empty", 'name: ""\napp: cloth\n' + OK)
rj("name_long", "name: " + "n" * 300 + "\napp: cloth\n" + OK)
rj("no_success", H)
rj("success_empty", H + "success: []\n")

# ---- cloths ----
for k, v in [("particles", "[1, 1]"), ("particles", "[513, 2]"), ("particles", "[2.5, 2]"), ("particles", "[a, b]"),
             ("particles", "[2]"), ("particles", "[99999999999, 2]"), ("size", "[0, 1]"), ("size", "[100, 1]"),
             ("size", "big"), ("z", "-1"), ("z", "11"), ("mass", "0"), ("mass", "-1"), ("mass", "1e300"),
             ("mass", "1e-300"), ("tear_ratio", "[1, 2]"), ("tear_ratio", "[1e300, 2, 2]"), ("stiffness", "[2, 0, 0]"),
             ("center", "[1e300, 0]"), ("center", "[.nan, 0]"), ("center", "[.inf, 0]"), ("colour", "red")]:
    rj(f"cloth_{k}_{len(reject)}", H + "scene:\n  cloths:\n    - {" + f"{k}: {v}" + "}\n" + OK)
rj("cloth_item_scalar", H + "scene:\n  cloths:\n    - 3\n" + OK)
rj("cloths_map", H + "scene:\n  cloths: {a: 1}\n" + OK)
rj("cloths_40_of_512", H + "scene:\n  cloths:\n" + "    - {particles: [512, 512]}\n" * 40 + OK)
rj("cloths_too_many", H + "scene:\n  cloths:\n" + "    - {particles: [2, 2]}\n" * 65 + OK)

# ---- shapes ----
for v in ["{type: cone, center: [0, 0, 0]}", "{type: box, center: [0, 0, 0]}", "{type: box, center: [0, 0, 0], half: [0, 1, 1]}",
          "{type: box, center: [0, 0, 0], half: [-1, 1, 1]}", "{type: sphere, center: [0, 0, 0], radius: 1e300}",
          "{type: sphere, center: [0, 0, 0], radius: 0}", "{type: sphere, center: [0, 0, 0], radius: 0.1, friction: 2}",
          "{type: capsule, center: [0, 0, 0], radius: 0.1}", "{type: sphere, radius: 0.1}",
          "{type: sphere, center: [0, 1e300, 0], radius: 0.1}"]:
    rj(f"shape_{len(reject)}", H + "scene:\n  shapes:\n    - " + v + "\n" + OK)
rj("robot_in_cloth", H + "scene:\n  robot: true\n" + OK)
rj("towel_in_cloth", H + "scene:\n  towel: {}\n" + OK)
rj("region_half_zero", H + "scene:\n  region: {half: [0, 1]}\n" + OK)
rj("region_center_huge", H + "scene:\n  region: {center: [1e300, 0, 0]}\n" + OK)

# ---- operator ----
for v in ["- jump: 3", "- move: {to: {a: [0, 0]}}", "- move: {to: {a: [0, 0]}, duration: 1}", "- up: a",
          "- raise: {fingers: a, dz: 0.1, duration: 1}", "- rotate: {fingers: [a], about: [0, 0], angle_deg: 90, duration: 1}",
          "- wait: -1", "- wait: 1e9", "- tap: [1e300, 0]", "- stroke: {path: [[0, 0]], duration: 1}", "- mode: bogus",
          "- hotkey: {bogus: true}", "- hotkey: {lift: maybe}", "- tilt: {pitch_deg: 100, duration: 1}",
          "- pinch: {fingers: [a], at: [0, 0], width: 0.1}", "- pinch: {fingers: [a, a], at: [0, 0], width: 0.1}",
          "- pinch: {fingers: [a, b], at: [0, 0], on: cup, width: 0.1}",
          "- pinch: {fingers: [a, b], at: [0, 0], width: 0.1, duration: 1}", "- [down, a]",
          "- {down: {a: [0, 0]}, up: a}", "- down: {a: [$nope, 0]}", "- down: {a: [1/0, 0]}",
          "- down: {a: [\"((((((((((((((((((((1\", 0]}", "- down: {a: [\"$a +* 2\", 0]}", "- down: {a: [1e300, 0]}",
          "- down: {a: {on: ../x}}", "- down: []"]:
    rj(f"step_{len(reject)}", H + CLOTH + "operator:\n  " + v + "\n" + OK)
rj("steps_over_budget", H + "operator:\n" + "  - wait: 0\n" * 10001 + OK)

# ---- tracks ----
key = "[[0, 0.5, 0.5], [1, 0.6, 0.5]]"
for v in ["rate_hz: 0", "rate_hz: 100000", "tilt_alpha: 0", "tilt_alpha: 2"]:
    rj(f"track_{len(reject)}", H + f"track:\n  {v}\n  touches:\n    - {{id: 1, keys: {key}}}\n" + OK)
rj("track_1e10_samples", H + "track:\n  rate_hz: 10000\n  touches:\n    - {id: 1, keys: [[0, 0.5, 0.5], [1e6, 0.6, 0.5]]}\n" + OK)
rj("track_tiny_alpha", H + "track:\n  tilt_alpha: 1e-6\n  tilt: [[0, 0.1]]\n" + OK)
rj("track_keys_backwards", H + "track:\n  touches:\n    - {id: 1, keys: [[1, 0.5, 0.5], [0, 0.6, 0.5]]}\n" + OK)
rj("track_u_out", H + "track:\n  touches:\n    - {id: 1, keys: [[0, 2, 0.5]]}\n" + OK)
rj("track_dup_id", H + f"track:\n  touches:\n    - {{id: 1, keys: {key}}}\n    - {{id: 1, keys: {key}}}\n" + OK)
rj("track_and_operator", H + f"operator:\n  - wait: 1\ntrack:\n  touches:\n    - {{id: 1, keys: {key}}}\n" + OK)

# ---- criteria ----
for v in ["{measure: bogus, min: 1}", "{measure: finite}", "{measure: finite, min: 2, max: 1}",
          "{measure: object_rise, min: 1}", "{measure: finite, min: 1, at: -1}", "{measure: finite, min: 1, during: [2, 1]}",
          "{measure: finite, min: 1, cloth: 99999999999}", "{measure: finite, min: 1, cloth: -5}",
          "{measure: finite, min: 1, name: \"\\e[31mred\"}", "{measure: finite, min: 1e400}"]:
    rj(f"criterion_{len(reject)}", H + "success:\n  - " + v + "\n")

# ---- teleop objects: names reach the file system ----
for v in ["../table", "../../../../etc/passwd", "cup(", "a b", "\"\"", "no_such_object", "[cup]"]:
    rj(f"object_{len(reject)}", T + "  objects:\n    - {name: " + v + "}\n" + OK)
rj("teleop_no_robot", "name: t\napp: teleop\n" + OK)
rj("towel_no_table", "name: t\napp: teleop\nscene:\n  robot: true\n  towel: {}\n" + OK)

# ---- YAML level: syntax, keys, nesting, aliases, encodings ----
rj("syntax_unclosed", H + "scene: {cloths: [\n" + OK)
rj("syntax_tab_indent", H + "scene:\n\tcloths: []\n" + OK)
rj("key_sequence", H + "random:\n  [a, b]: [0, 1]\n" + OK)
rj("key_map", H + "{a: 1}: 2\n" + OK)
rj("key_alias", H + "description: &d x\n*d : 3\n" + OK)
rj("duplicate_top", H + "time_limit: 2\ntime_limit: 3\n" + OK)
rj("duplicate_nested", H + "scene:\n  cloths:\n    - {mass: 0.1, mass: 0.2}\n" + OK)
rj("duplicate_random", H + "random:\n  a: [0, 1]\n  a: [2, 3]\n" + OK)
rj("deep_flow", H + "description: " + "[" * 200 + "\n" + OK)
rj("deep_block", H + "".join("  " * i + f"k{i}:\n" for i in range(60)) + OK)
bomb = H + "random:\n  a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
for i in range(1, 12):
    bomb += f"  a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]\n"
rj("alias_bomb", bomb + OK)
rj("alias_in_operator", H + "x: &w\n  - wait: 1\noperator: [*w, *w]\n" + OK)
reject["utf8_invalid.yaml"] = (H + "description: \"caf\xe9\"\n" + OK).encode("latin-1")
reject["binary.yaml"] = bytes(random.Random(14).randrange(256) for _ in range(600))
reject["nul_bytes.yaml"] = b"name: c\x00\x00\napp: cloth\n" + OK.encode()
reject["utf16.yaml"] = "\ufeffname: c\napp: cloth\n".encode("utf-16-le")
rj("empty", "")
rj("comment_only", "# nothing\n")
rj("root_list", "- name: c\n")
rj("root_scalar", "just words\n")
rj("two_documents", H + OK + "---\n" + H + OK)
rj("crlf_bad_key", (H + "colour: red\n" + OK).replace("\n", "\r\n"))

# ---- odd but valid: must run within budgets ----
run = {
    "unicode_name": "name: \"caf\u00e9 \u65e5\u672c \U0001F9F5\"\napp: cloth\ntime_limit: 0.2\n" + CLOTH + OK,
    "crlf": ("name: crlf\napp: cloth\ntime_limit: 0.2\n" + CLOTH + OK).replace("\n", "\r\n"),
    "legit_alias": "name: alias\napp: cloth\ntime_limit: 0.2\nscene:\n  cloths:\n    - &c {size: [0.3, 0.3], particles: [6, 6]}\n    - *c\n" + OK,
    "tiny_time": "name: tiny\napp: cloth\ntime_limit: 0.01\n" + CLOTH + OK,
    "huge_seed": "name: seed\napp: cloth\nseed: 1099511627776\ntime_limit: 0.1\nrandom: {a: [0, 1]}\n" + CLOTH + OK,
    "long_description": "name: desc\napp: cloth\ntime_limit: 0.1\ndescription: \"" + "d" * 50000 + "\"\n" + CLOTH + OK,
    "many_criteria": "name: crit\napp: cloth\ntime_limit: 0.1\n" + CLOTH + "success:\n" + "  - {measure: finite, min: 1}\n" * 500,
    "many_waits": "name: waits\napp: cloth\ntime_limit: 0.2\n" + CLOTH + "operator:\n" + "  - wait: 0\n" * 5000 + OK,
    "edge_values": "name: edge\napp: cloth\ntime_limit: 0.1\nscene:\n  cloths:\n    - {center: [100, -100], size: [20, 0.02], particles: [512, 2], mass: 1e-6}\n" + OK,
    "moves_outside_pad": "name: out\napp: cloth\ntime_limit: 0.5\n" + CLOTH + "operator:\n  - down: {a: [0, 0]}\n  - move: {to: {a: [90, 90]}, duration: 0.2}\n  - up: a\n" + OK,
}

# ---- recordings ----
S = '00000001.00000000 /sticky/start s "sticky 0.1"\n'
F = ['00000001.00000000 /tuio/2Dcur ss "source" "s"\n', '00000001.00000000 /tuio/2Dcur si "alive" 1\n',
     '00000001.00000000 /tuio/2Dcur sifffff "set" 1 0.5 0.5 0 0 0\n', '00000001.00000000 /tuio/2Dcur si "fseq" 1\n']
FRAME = "".join(F)
rec_reject = {
    "time_tag_bad_hex": S + "0000000G.00000000 /tuio/2Dcur si \"fseq\" 1\n",
    "time_tag_short": S + "0001.00 /tuio/2Dcur si \"fseq\" 1\n",
    "path_missing_slash": S + "00000001.00000000 tuio/2Dcur si \"fseq\" 1\n",
    "path_only_tag": S + "00000001.00000000\n" + FRAME,
    "int_not_int": S + "00000001.00000000 /tuio/2Dcur si \"fseq\" 1.5\n" + FRAME,
    "int_overflow": S + "00000001.00000000 /tuio/2Dcur si \"fseq\" 99999999999\n" + FRAME,
    "float_garbage": S + "00000001.00000000 /tuio/2Dcur sifffff \"set\" 1 x 0.5 0 0 0\n" + FRAME,
    "arg_missing": S + "00000001.00000000 /tuio/2Dcur sifffff \"set\" 1 0.5\n" + FRAME,
    "extra_text": S + "00000001.00000000 /tuio/2Dcur si \"fseq\" 1 2 3\n" + FRAME,
    "string_unquoted": S + "00000001.00000000 /tuio/2Dcur s alive\n" + FRAME,
    "string_unterminated_mid": S + "00000001.00000000 /tuio/2Dcur s \"alive\n" + FRAME,
    "type_blob": S + "00000001.00000000 /tuio/2Dcur b 00ff\n" + FRAME,
    "char_bad": S + "00000001.00000000 /x c 'ab'\n" + FRAME,
    "bool_bad": S + "00000001.00000000 /x T yes\n" + FRAME,
    "sender_int": S + "00000001.00000000 /sticky/sender i 3\n" + FRAME,
    "settings_odd": S + "00000001.00000000 /sticky/settings sd \"touch_timeout_s\" 1 \"flip_u\"\n".replace(" sd ", " sds ") + FRAME,
    "settings_range": S + "00000001.00000000 /sticky/settings si \"tilt_axis\" 7\n" + FRAME,
    "settings_nan": S + "00000001.00000000 /sticky/settings sd \"touch_timeout_s\" nan\n" + FRAME,
    "settings_negative": S + "00000001.00000000 /sticky/settings sd \"touch_timeout_s\" -5\n" + FRAME,
    "types_quoted": S + "00000001.00000000 /tuio/2Dcur \"si\" \"fseq\" 1\n" + FRAME,
    "escape_in_error": S + "\x1b]0;owned\x07 /tuio/2Dcur si \"fseq\" 1\n" + FRAME,
    "crlf_bad_line": (S + FRAME + "00000001.00000000 /tuio/2Dcur si \"fseq\" x\n" + FRAME).replace("\n", "\r\n"),
}
rec_reject_bytes = {
    "binary": bytes(random.Random(7).randrange(256) for _ in range(400)) + b"\n",
    "nul_in_line": (S + "00000001.00000000 /tuio/2Dcur si \"fseq\" \x001\n" + FRAME).encode(),
}
many_sources = S + "".join(
    f'00000001.{k:08x} /tuio/2Dcur ss "source" "s{k}"\n00000001.{k:08x} /tuio/2Dcur si "alive" 1\n'
    f'00000001.{k:08x} /tuio/2Dcur sifffff "set" 1 0.5 0.5 0 0 0\n00000001.{k:08x} /tuio/2Dcur si "fseq" 1\n'
    for k in range(1000))
many_senders = S + "".join(f'00000001.{k:08x} /sticky/sender s "10.0.{k // 250}.{k % 250}:1"\n'
                           f'00000001.{k:08x} /tuio/2Dcur s "alive"\n' for k in range(3000))
rec_replay = {
    "cut_last_line": S + FRAME + '00000001.80000000 /tuio/2Dcur sifffff "set" 1 0.',
    "newline_escapes": S + FRAME.replace('"s"', '"two\\nlines\\r\\x01"'),
    "invalid_utf8_source": (S + FRAME.replace('"s"', '"\xff\xfe"')).encode("latin-1"),
    "terminal_escape_source": S + FRAME.replace('"s"', '"\x1b]0;owned\x07\x1b[2J"'),
    "long_source": S + FRAME.replace('"s"', '"' + "L" * 10000 + '"'),
    "sources_1000": many_sources,
    "senders_3000": many_senders,
    "fseq_wrap": S + FRAME.replace('"fseq" 1', '"fseq" 2147483647') + FRAME.replace('"fseq" 1', '"fseq" -2147483647'),
    "velocity_huge": S + FRAME.replace("sifffff \"set\" 1 0.5 0.5 0 0 0", "siffddf \"set\" 1 0.5 0.5 1e300 -1e300 0"),
    "coordinates_nan": S + FRAME.replace("0.5 0.5", "nan inf"),
    "coordinates_out": S + FRAME.replace("0.5 0.5", "7 -3"),
    "late_frames": S + FRAME.replace('"fseq" 1', '"fseq" 10') + FRAME.replace('"fseq" 1', '"fseq" 5'),
    "time_backwards": S + FRAME.replace("00000001.", "00000009.") + FRAME,
    "immediate_tags": S + FRAME.replace("00000001.00000000", "00000000.00000001"),
    "empty": "",
    "blank_lines": "\n\n  \n\t\n",
    "start_end_only": S + "00000002.00000000 /sticky/end\n",
    "unknown_addresses": S + "00000001.00000000 /\xe2\x98\x83 s \"x\"\n00000001.00000000 /tuio/3Dobj s \"set\"\n" + FRAME,
    "key_garbage": S + "00000001.00000000 /sticky/key s \"bogus\"\n" + FRAME,
    "alive_1000_ids": S + "00000001.00000000 /tuio/2Dcur s" + "i" * 1000 + ' "alive"' + " 1" * 1000 + "\n" + FRAME,
    "accel_zero": S + "00000001.00000000 /acxyz fff 0 0 0\n00000001.00000000 /acxyz fff nan 1 1\n" + FRAME,
    "blob_bad": S + "00000001.00000000 /tuio/2Dblb sifffffffffff \"set\" 1 0.5 0.5 0 9 9 9 0 0 0 0 0\n" + FRAME,
    "oscdump_style": "00000001.00000000 /tuio/2Dcur ss \"source\" \"oscdump\"\n" + FRAME.replace("0.5 0.5", "0.500000 0.500000"),
    "crlf": (S + FRAME).replace("\n", "\r\n"),
    # The session ran with --flip-u: a replay without flags mirrors u as live did.
    "settings_flip_u": S + '00000001.00000000 /sticky/settings si "flip_u" 1\n' + FRAME.replace("0.5 0.5", "0.25 0.5"),
}
# Replayed through the cloth app: a time tag far in the future is refused by the
# replay budget instead of stepping for ever.
rec_app_reject = {"future_time_tag": S + FRAME + "F0000000.00000000 /tuio/2Dcur si \"fseq\" 2\n"}


def write(folder, name, content, ext):
    path = os.path.join(HERE, folder, name if name.endswith(ext) else name + ext)
    with open(path, "wb") as f:
        f.write(content if isinstance(content, bytes) else content.encode("utf-8", "surrogateescape"))


def main():
    for folder in ["scenarios/reject", "scenarios/run", "recordings/reject", "recordings/replay", "recordings/app_reject"]:
        shutil.rmtree(os.path.join(HERE, folder), ignore_errors=True)
        os.makedirs(os.path.join(HERE, folder))
    for n, t in reject.items():
        write("scenarios/reject", n, t, ".yaml")
    for n, t in run.items():
        write("scenarios/run", n, t, ".yaml")
    for n, t in list(rec_reject.items()) + list(rec_reject_bytes.items()):
        write("recordings/reject", n, t, ".osc")
    for n, t in rec_replay.items():
        write("recordings/replay", n, t, ".osc")
    for n, t in rec_app_reject.items():
        write("recordings/app_reject", n, t, ".osc")
    print(f"{len(reject)} + {len(run)} scenarios, {len(rec_reject) + len(rec_reject_bytes)} + {len(rec_replay)} + "
          f"{len(rec_app_reject)} recordings")


if __name__ == "__main__":
    main()
