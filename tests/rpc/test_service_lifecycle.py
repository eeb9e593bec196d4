"""The server as an operator sees it: health, reflection, security, stopping and crashing.

``kill -9`` right after acknowledged writes loses none of them; SIGTERM ends open
dialogs with a status and closes the KB; the server listens on loopback unless told
otherwise, and then only with a token; grpcurl-style clients find every service and
call it through reflection alone, with no generated code.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import threading

import grpc
import pytest
from google.protobuf import descriptor_pool, message_factory
from grpc_health.v1 import health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha.proto_reflection_descriptor_database import ProtoReflectionDescriptorDatabase

from homekb.rpc.client import HomekbClient, ServiceError
from homekb.api.types import LiteralValue
from homekb.v1 import command_pb2_grpc
from homekb_server import Stream, homekb_command, start_server


# ---------------------------------------------------------------- health and reflection


def test_health_checking_is_standard(server):
    channel = grpc.insecure_channel(server.address)
    try:
        health = health_pb2_grpc.HealthStub(channel)
        for service in ("", "homekb.v1.Knowledge", "homekb.v1.Command"):
            reply = health.Check(health_pb2.HealthCheckRequest(service=service), timeout=30)
            assert reply.status == health_pb2.HealthCheckResponse.SERVING, service
        with pytest.raises(grpc.RpcError) as info:
            health.Check(health_pb2.HealthCheckRequest(service="homekb.v1.Nothing"), timeout=30)
        assert info.value.code() == grpc.StatusCode.NOT_FOUND
    finally:
        channel.close()


def test_reflection_lists_the_services_and_a_generic_client_can_call_them(server):
    channel = grpc.insecure_channel(server.address)
    try:
        db = ProtoReflectionDescriptorDatabase(channel)
        services = set(db.get_services())
        assert {"homekb.v1.Knowledge", "homekb.v1.Command", "grpc.health.v1.Health",
                "grpc.reflection.v1alpha.ServerReflection"} <= services
        # as grpcurl does: descriptors from the server only, then a call
        pool = descriptor_pool.DescriptorPool(db)
        knowledge = pool.FindServiceByName("homekb.v1.Knowledge")
        assert {"Query", "AssertFacts", "Export", "GetAllClassesOfIndividual"} <= {
            m.name for m in knowledge.methods}
        command = pool.FindServiceByName("homekb.v1.Command")
        converse = command.FindMethodByName("Converse")
        assert converse.client_streaming and converse.server_streaming
        query = knowledge.FindMethodByName("Query")
        request_cls = message_factory.GetMessageClass(query.input_type)
        answer_cls = message_factory.GetMessageClass(query.output_type)
        call = channel.unary_unary("/homekb.v1.Knowledge/Query",
                                   request_serializer=request_cls.SerializeToString,
                                   response_deserializer=answer_cls.FromString)
        answer = call(request_cls(query="Drink and (hasDefaultLocation some Table)"), timeout=30)
        assert [r.name for r in answer.results] == ["bottle_of_water"]
    finally:
        channel.close()


# ---------------------------------------------------------------- crash and stop


def test_kill_9_right_after_acknowledged_writes_loses_none(tmp_path):
    data = tmp_path / "data"
    srv = start_server(data)
    acked: list[int] = []
    stop = threading.Event()
    enough = threading.Event()

    def facts(i):
        return [(f"hw:seen_{i}", "rdf:type", "Toy"),
                (f"hw:seen_{i}", "rdfs:label", LiteralValue(f"seen toy {i}")),
                (f"hw:seen_{i}", "home:isOn", "hw:coffee_table"),
                (f"hw:seen_{i}", "home:colour", LiteralValue("red" + "x" * (i % 50)))]

    def writer():
        with srv.client(timeout=30) as c:
            for i in range(400):  # bounded; the server dies long before
                if stop.is_set():
                    return
                try:
                    outcome = c.assert_facts(facts(i))
                except ServiceError:
                    return  # the server is gone
                assert outcome.accepted
                acked.append(i)
                if len(acked) >= 25:
                    enough.set()

    t = threading.Thread(target=writer)
    t.start()
    assert enough.wait(120), srv.output()
    srv.kill()  # while the writer is still writing
    stop.set()
    t.join(60)
    assert len(acked) >= 25
    again = start_server(data)
    try:
        with again.client() as c:
            toys = {e.name for e in c.ask("Toy").results}
            for i in acked:
                assert f"seen_{i}" in toys, i
                (place, _), = c.known_locations(f"hw:seen_{i}")
                assert place.name == "coffee_table"
                assert [v.value for v in c.get_data_prop_values_of_indiv(f"hw:seen_{i}", "colour")] == [
                    "red" + "x" * (i % 50)]
            # the write in flight at the kill, if any, is all there or not at all
            unacked = max(acked) + 1
            if f"seen_{unacked}" in toys:
                assert c.known_locations(f"hw:seen_{unacked}")
                assert c.get_data_prop_values_of_indiv(f"hw:seen_{unacked}", "colour")
            assert c.check() == []
    finally:
        assert again.terminate() == 0, again.output()


def test_sigterm_ends_dialogs_with_a_status_and_keeps_the_knowledge(tmp_path):
    data = tmp_path / "data"
    srv = start_server(data, "--grace", "10")
    with srv.client() as c:
        assert c.assert_facts([("hw:hammer", "home:isOn", "hw:lobby_table")]).accepted
    channel = grpc.insecure_channel(srv.address)
    try:
        dialog = Stream(command_pb2_grpc.CommandStub(channel))
        dialog.say("Find a drink")
        assert dialog.next().WhichOneof("turn") == "question"  # waiting for the user
        assert srv.terminate() == 0, srv.output()
        with pytest.raises(grpc.RpcError) as info:
            dialog.next()
        assert info.value.code() == grpc.StatusCode.UNAVAILABLE
        assert "shutting down" in info.value.details()
    finally:
        channel.close()
    out = srv.output()
    assert "stopping" in out and "stopped; the KB is closed" in out
    again = start_server(data)
    try:
        with again.client() as c:
            assert [p.name for p, _ in c.known_locations("hammer")] == ["lobby_table"]
    finally:
        assert again.terminate() == 0


# ---------------------------------------------------------------- where and how it listens


def run_serve(*args, timeout=120, env=None):
    return subprocess.run(homekb_command() + ["serve", *args], capture_output=True, text=True,
                          timeout=timeout, env=env, stdin=subprocess.DEVNULL)


def test_only_loopback_without_an_explicit_flag(tmp_path):
    out = run_serve("--listen", "0.0.0.0:0", "--data-dir", str(tmp_path))
    assert out.returncode == 2
    assert "not a loopback address" in out.stderr and "--allow-remote" in out.stderr
    out = run_serve("--listen", "0.0.0.0:0", "--allow-remote", "--data-dir", str(tmp_path),
                    env={k: v for k, v in os.environ.items() if k != "HOMEKB_TOKEN"})
    assert out.returncode == 2 and "needs a token" in out.stderr
    out = run_serve("--listen", "nonsense", "--data-dir", str(tmp_path))
    assert out.returncode == 2 and "expected HOST:PORT" in out.stderr
    out = run_serve("--tls-cert", str(tmp_path / "c.pem"), "--data-dir", str(tmp_path))
    assert out.returncode == 2 and "both --tls-cert and --tls-key" in out.stderr


def test_a_port_in_use_is_refused(server, tmp_path):
    port = server.address.rsplit(":", 1)[1]
    out = run_serve("--listen", f"127.0.0.1:{port}", "--data-dir", str(tmp_path / "other"))
    assert out.returncode == 1, out.stdout + out.stderr
    assert "cannot listen on 127.0.0.1:" in out.stderr


@pytest.fixture(scope="module")
def tls_files(tmp_path_factory):
    openssl = shutil.which("openssl")
    if openssl is None:
        pytest.skip("openssl is needed to make a test certificate")
    d = tmp_path_factory.mktemp("tls")
    subprocess.run([openssl, "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2",
                    "-keyout", str(d / "key.pem"), "-out", str(d / "cert.pem"), "-subj", "/CN=localhost",
                    "-addext", "subjectAltName=DNS:localhost,IP:127.0.0.1"],
                   check=True, capture_output=True)
    (d / "token").write_text("s3cret-token\n")
    (d / "token").chmod(0o600)
    return d


def test_a_token_file_others_can_read_is_refused(tmp_path):
    token = tmp_path / "token"
    token.write_text("s3cret-token\n")
    token.chmod(0o644)
    out = run_serve("--token-file", str(token), "--data-dir", str(tmp_path))
    assert out.returncode == 2 and "can be read by other users" in out.stderr and "chmod 600" in out.stderr


def test_tls_and_a_bearer_token(tls_files, tmp_path):
    srv = start_server(tmp_path / "data", "--tls-cert", str(tls_files / "cert.pem"),
                       "--tls-key", str(tls_files / "key.pem"), "--token-file", str(tls_files / "token"))
    roots = (tls_files / "cert.pem").read_bytes()
    try:
        assert "TLS, token required" in srv.output()
        with HomekbClient(srv.address, root_certificates=roots, token="s3cret-token") as c:
            assert [e.name for e in c.ask("Mug", kind="superclasses", direct=True).results] == ["Cup"]
            assert c.say("Find a drink", answers=["the milk"]).ok
        with HomekbClient(srv.address, root_certificates=roots, token="") as c:
            assert c.health() == "SERVING"  # health needs no token
            with pytest.raises(ServiceError, match="needs a token") as info:
                c.ask("Mug")
            assert info.value.status == grpc.StatusCode.UNAUTHENTICATED
            with pytest.raises(ServiceError) as info:
                c.say("Find a drink")
            assert info.value.status == grpc.StatusCode.UNAUTHENTICATED
        with HomekbClient(srv.address, root_certificates=roots, token="wrong") as c:
            with pytest.raises(ServiceError, match="refused") as info:
                c.check()
            assert info.value.status == grpc.StatusCode.UNAUTHENTICATED
        with HomekbClient(srv.address, token="s3cret-token", timeout=10) as c:  # no TLS: no talk
            with pytest.raises(ServiceError) as info:
                c.ask("Mug")
            assert info.value.status == grpc.StatusCode.UNAVAILABLE
    finally:
        assert srv.terminate() == 0, srv.output()


def test_the_token_may_come_from_the_environment(tmp_path):
    srv = start_server(tmp_path / "data", env={"HOMEKB_TOKEN": "from-env"})
    try:
        with HomekbClient(srv.address, token="from-env") as c:
            assert c.check() == []
        with HomekbClient(srv.address, token="") as c:
            with pytest.raises(ServiceError) as info:
                c.check()
            assert info.value.status == grpc.StatusCode.UNAUTHENTICATED
    finally:
        assert srv.terminate() == 0


def test_a_data_directory_in_use_is_refused(server):
    """A second process on the same store would run read-only and lose what it acknowledged."""
    out = run_serve("--listen", "127.0.0.1:0", "--data-dir", str(server.data_dir))
    assert out.returncode == 1
    assert f"is in use by process {server.proc.pid}" in out.stderr
    with server.client() as c:  # the first one serves on
        assert c.check() == []
