"""``shipsim policy``: inspect and convert saved policy folders.

- ``shipsim policy info <folder|name>``: verify every file against the manifest and print the
  algorithm, network, observations and env settings;
- ``shipsim policy convert <folder> [--out <folder>]``: turn an old pickle-based folder
  (``model.zip``, ``vecnormalize.pkl``) into the safe format of
  :mod:`agents.policy_format`. Converting unpickles the old files, which can run code: convert
  only folders whose origin you trust.
"""

from __future__ import annotations

import argparse

__all__ = ["register"]


def register(subparsers) -> None:
    """Add the ``policy`` sub-command and its actions."""
    p = subparsers.add_parser("policy", help="inspect, verify and convert saved policies",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="policy_command", metavar="ACTION", required=True)
    i = sub.add_parser("info", help="verify a policy folder and print what it holds")
    i.add_argument("policy", help="policy folder or shipped policy name")
    i.set_defaults(func=_info)
    c = sub.add_parser("convert", help="convert an old pickle-based policy folder (trusted "
                                       "folders only: the old files are unpickled)")
    c.add_argument("folder", help="old-format policy folder (model.zip, vecnormalize.pkl)")
    c.add_argument("--out", default=None,
                   help="folder to write (default: convert in place, removing the old files)")
    c.set_defaults(func=_convert)


def _info(args) -> int:
    from agents.policy import resolve_policy_path
    from agents.policy_format import read_policy, verify

    folder = resolve_policy_path(args.policy)
    files = verify(folder)
    saved = read_policy(folder)
    meta, net = saved.meta, saved.meta.get("network", {})
    env = meta.get("env", {})
    print(f"policy {meta.get('name', folder.name)!r} in {folder}: {meta.get('algorithm')}, "
          f"net_arch {net.get('net_arch')}, {net.get('activation')}, "
          f"{net.get('n_observations')} observations, {len(net.get('action_low', []))} actions")
    print(f"  env: scenario {env.get('scenario')}, action_mode {env.get('action_mode')}, "
          f"control_interval {env.get('control_interval')} s")
    for name, digest in files.items():
        print(f"  ok  {name}  sha256 {digest[:16]}...")
    return 0


def _convert(args) -> int:
    from agents.policy_format import convert_legacy

    out = convert_legacy(args.folder, args.out)
    print(f"converted {args.folder} -> {out} (weights.pt, normalization.npz, manifest.json)")
    return 0
