#!/usr/bin/env python3
"""Regenerate the Python code of the gRPC API from protos/homekb/v1/*.proto.

The generated modules are committed (server/homekb/v1/*_pb2*.py, with .pyi stubs) so
that an install needs no code generation; tests/test_service_protos.py checks they are
what this script makes from the current .proto files. Run after editing a .proto:

    .venv/bin/python scripts/gen_protos.py            # writes server/homekb/v1/
    .venv/bin/python scripts/gen_protos.py --out DIR  # writes DIR/homekb/v1/ instead
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PROTO_ROOT = ROOT / "protos"


def proto_files() -> list[Path]:
    """The API's .proto files, relative to protos/ (their import paths)."""
    return sorted(p.relative_to(PROTO_ROOT) for p in (PROTO_ROOT / "homekb" / "v1").glob("*.proto"))


def generate(out: Path) -> list[Path]:
    """Run protoc (from grpcio-tools) into ``out``; returns the files written."""
    import grpc_tools
    from grpc_tools import protoc

    well_known = Path(grpc_tools.__file__).parent / "_proto"
    out.mkdir(parents=True, exist_ok=True)
    args = ["grpc_tools.protoc", f"-I{PROTO_ROOT}", f"-I{well_known}",
            f"--python_out={out}", f"--pyi_out={out}", f"--grpc_python_out={out}",
            *[str(p) for p in proto_files()]]
    if protoc.main(args) != 0:
        raise SystemExit("protoc failed (see above)")
    return sorted((out / "homekb" / "v1").glob("*_pb2*.py*"))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "server",
                        help="output root; files go to OUT/homekb/v1/ (default: server/)")
    args = parser.parse_args()
    for f in generate(args.out):
        print(f"wrote {f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
