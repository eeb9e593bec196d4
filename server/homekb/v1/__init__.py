"""The gRPC API, version 1: code generated from protos/homekb/v1/*.proto.

Do not edit the ``*_pb2*.py`` modules: edit the .proto files and run
``scripts/gen_protos.py``. The proto package ``homekb.v1`` is this import package,
so the generated imports (``from homekb.v1 import types_pb2``) resolve here.
"""
