"""A typed client of hotbed-server's hotbed.v1.SimulationService (proto/hotbed/v1/service.proto).

    from hotbed import Client

    with Client("127.0.0.1:50051") as client:
        job = client.submit("cases/demo.json", overrides={"numerics.duration_s": 0.05})
        for event in client.watch(job.id):
            ...
        client.fetch(job.id, "out/demo")

Requests and answers are the generated protobuf messages (hotbed.pb); every failed call raises
HotbedError with the gRPC status code and the field violations the server sent.
"""
from __future__ import annotations

import copy
import hashlib
import json
import os
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping, Optional, Sequence, Union

import grpc
from google.protobuf import json_format, text_format

from hotbed.pb import case_pb2, error_details_pb2, service_pb2, service_pb2_grpc, status_pb2

CaseSpec = case_pb2.CaseSpec
Job = service_pb2.Job
JobEvent = service_pb2.JobEvent
JobState = service_pb2.JobState

DEFAULT_ADDRESS = "127.0.0.1:50051"
TERMINAL_STATES = frozenset((service_pb2.JOB_STATE_SUCCEEDED, service_pb2.JOB_STATE_FAILED,
                             service_pb2.JOB_STATE_CANCELLED))
ARTIFACTS = ("results.h5", "results.xmf", "checkpoint.h5", "case.json", "log.txt")
_TEXT_SUFFIXES = (".textproto", ".txtpb", ".pbtxt")
_STATUS_DETAILS_KEY = "grpc-status-details-bin"

CaseLike = Union[Mapping[str, Any], str, os.PathLike, case_pb2.CaseSpec]
StateLike = Union[int, str]


@dataclass(frozen=True)
class FieldViolation:
    """One invalid field: its path from the request message and what is wrong with it."""

    field: str  # e.g. "case_spec.contact.restitution"
    description: str


@dataclass(eq=False)
class HotbedError(Exception):
    """A failed call: the gRPC status code, the message and the rich error details.

    field_violations holds the google.rpc.BadRequest violations of an INVALID_ARGUMENT; details
    every message of the google.rpc.Status (BadRequest, ResourceInfo, PreconditionFailure, ...)
    that this package knows, unpacked.
    """

    code: grpc.StatusCode
    message: str
    field_violations: list = field(default_factory=list)
    details: list = field(default_factory=list)

    def __post_init__(self) -> None:
        super().__init__(self.message)

    def __str__(self) -> str:
        text = f"{self.code.name}: {self.message}"
        for v in self.field_violations:
            text += f"\n  {v.field}: {v.description}"
        return text

    @classmethod
    def from_rpc_error(cls, error: grpc.RpcError) -> "HotbedError":
        """Decodes a grpc.RpcError, including the google.rpc.Status trailer."""
        code = error.code() if hasattr(error, "code") else grpc.StatusCode.UNKNOWN
        message = error.details() if hasattr(error, "details") else str(error)
        violations, details = [], []
        trailers = error.trailing_metadata() if hasattr(error, "trailing_metadata") else None
        for key, value in trailers or ():
            if key != _STATUS_DETAILS_KEY:
                continue
            status = status_pb2.Status.FromString(value)
            message = status.message or message
            for any_detail in status.details:
                detail = _unpack(any_detail)
                if detail is None:
                    continue
                details.append(detail)
                if isinstance(detail, error_details_pb2.BadRequest):
                    violations.extend(FieldViolation(v.field, v.description)
                                      for v in detail.field_violations)
        return cls(code, message or "", violations, details)


_DETAIL_TYPES = tuple(getattr(error_details_pb2, name) for name in (
    "BadRequest", "ResourceInfo", "PreconditionFailure", "QuotaFailure", "ErrorInfo",
    "RetryInfo", "DebugInfo", "RequestInfo", "Help", "LocalizedMessage")
    if hasattr(error_details_pb2, name))


def _unpack(any_detail):
    for detail_type in _DETAIL_TYPES:
        if any_detail.Is(detail_type.DESCRIPTOR):
            detail = detail_type()
            any_detail.Unpack(detail)
            return detail
    return None


# ------------------------------------------------------------------------------------------
# States


def state_value(state: StateLike) -> int:
    """A JobState from its number or its name, with or without the prefix ("SUCCEEDED")."""
    if isinstance(state, int):
        return state
    name = state.upper()
    if not name.startswith("JOB_STATE_"):
        name = "JOB_STATE_" + name
    return service_pb2.JobState.Value(name)


def state_name(state: int) -> str:
    """The name of a JobState without its prefix, as the CLI spells it, e.g. "SUCCEEDED"."""
    return service_pb2.JobState.Name(state).removeprefix("JOB_STATE_")


# ------------------------------------------------------------------------------------------
# Cases

_PATH_PART = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")


def _parse_path(path: str) -> list:
    """"a.b[1].c" → ["a", "b", 1, "c"]."""
    keys: list = []
    for part in path.split("."):
        match = _PATH_PART.match(part)
        if not match:
            raise HotbedError(grpc.StatusCode.INVALID_ARGUMENT, f"bad override path {path!r}",
                              [FieldViolation("case_spec." + path, "not a field path")])
        keys.append(match.group(1))
        keys.extend(int(i) for i in re.findall(r"\[(\d+)\]", match.group(2)))
    return keys


def apply_overrides(case: dict, overrides: Optional[Mapping[str, Any]]) -> dict:
    """Sets fields of a case dict by dotted proto field path, e.g.
    {"contact.restitution": 0.8, "particles.species[1].count": 100}; a value of None removes
    the field (its default applies). Missing intermediate messages are created, and an index
    one past the end of a list appends to it. Changes and returns `case`."""
    for path, value in (overrides or {}).items():
        keys = _parse_path(path)
        node: Any = case
        try:
            for key, next_key in zip(keys, keys[1:]):
                if isinstance(key, int):
                    if key == len(node):  # one past the end: a new element
                        node.append([] if isinstance(next_key, int) else {})
                    node = node[key]
                else:
                    if key not in node or node[key] is None:
                        node[key] = [] if isinstance(next_key, int) else {}
                    node = node[key]
            last = keys[-1]
            if value is None:
                if isinstance(last, int):
                    del node[last]
                else:
                    node.pop(last, None)
            elif isinstance(last, int) and last == len(node):
                node.append(value)
            else:
                node[last] = value
        except (IndexError, KeyError, TypeError) as error:
            raise HotbedError(grpc.StatusCode.INVALID_ARGUMENT,
                              f"cannot set {path}: {error}",
                              [FieldViolation("case_spec." + path, str(error))]) from None
    return case


def case_to_dict(case: case_pb2.CaseSpec) -> dict:
    """A CaseSpec as a JSON-style dict with proto field names."""
    return json_format.MessageToDict(case, preserving_proto_field_name=True)


# The largest particle file a job carries: a submit must fit gRPC's 4 MiB message.
MAX_PARTICLE_FILE_BYTES = 3 << 20


def embed_particle_file(spec: case_pb2.CaseSpec, base_dir: Path) -> case_pb2.CaseSpec:
    """The case with its particle file carried along (particles.file content and sha256, the
    path cut to the file's name), as a server needs it: the server reads no client path. A
    relative path is taken from base_dir, the case file's folder. A case without a file, or
    one that carries it already, is returned as it is."""
    if not spec.particles.HasField("file") or spec.particles.file.content or \
            not spec.particles.file.path:
        return spec
    path = base_dir / spec.particles.file.path

    def refuse(message: str) -> HotbedError:
        return HotbedError(grpc.StatusCode.INVALID_ARGUMENT, f"particles.file.path: {message}",
                           [FieldViolation("particles.file.path", message)])

    try:
        data = path.read_bytes()
    except OSError as error:
        raise refuse(f"cannot read {str(path)!r}: {error.strerror}") from None
    if len(data) > MAX_PARTICLE_FILE_BYTES:
        raise refuse(f"{str(path)!r} holds {len(data)} bytes, more than a job can carry "
                     f"({MAX_PARTICLE_FILE_BYTES} bytes; gRPC messages stop at 4 MiB)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise refuse(f"{str(path)!r} is not UTF-8 text (byte {error.start}); particle files "
                     "are CSV or LAMMPS data text") from None
    if not text:
        raise refuse(f"{str(path)!r} is empty")
    carried = case_pb2.CaseSpec()
    carried.CopyFrom(spec)
    carried.particles.file.path = path.name
    carried.particles.file.content = text
    carried.particles.file.sha256 = hashlib.sha256(data).hexdigest()
    return carried


def load_case(case: CaseLike, overrides: Optional[Mapping[str, Any]] = None) -> case_pb2.CaseSpec:
    """A CaseSpec from a dict (proto or JSON field names), a file (JSON, or protobuf text
    format for .textproto/.txtpb/.pbtxt) or a CaseSpec, with `overrides` applied (see
    apply_overrides) and its particle file, if it names one, carried along
    (embed_particle_file; a relative path from the case file's folder, else the working
    directory). Unknown fields raise HotbedError(INVALID_ARGUMENT)."""
    base_dir = Path.cwd()
    if isinstance(case, case_pb2.CaseSpec):
        if not overrides:
            return embed_particle_file(case, base_dir)
        data = case_to_dict(case)
    elif isinstance(case, (str, os.PathLike)):
        path = Path(case)
        base_dir = path.parent
        text = path.read_text(encoding="utf-8")
        if path.suffix in _TEXT_SUFFIXES:
            try:
                spec = text_format.Parse(text, case_pb2.CaseSpec())
            except text_format.ParseError as error:
                raise HotbedError(grpc.StatusCode.INVALID_ARGUMENT, f"{path}: {error}") from None
            if not overrides:
                return embed_particle_file(spec, base_dir)
            data = case_to_dict(spec)
        else:
            data = json.loads(text)
    else:
        data = copy.deepcopy(dict(case))
    apply_overrides(data, overrides)
    try:
        spec = json_format.ParseDict(data, case_pb2.CaseSpec())
    except json_format.ParseError as error:
        raise HotbedError(grpc.StatusCode.INVALID_ARGUMENT, f"case: {error}") from None
    return embed_particle_file(spec, base_dir)


# ------------------------------------------------------------------------------------------
# The client


class Client:
    """A connection to hotbed-server.

    address: HOST:PORT; default $HOTBED_SERVER, else 127.0.0.1:50051. token: sent as
    `authorization: Bearer <token>`; default $HOTBED_TOKEN, else none. root_certificates: PEM
    bytes of the CA for a TLS server (`--tls-cert`); None: plain TCP unless `tls` is true (then
    the system's roots). timeout_s: deadline of each unary call [s].
    """

    def __init__(self, address: Optional[str] = None, token: Optional[str] = None, *,
                 tls: bool = False, root_certificates: Optional[bytes] = None,
                 timeout_s: float = 60.0) -> None:
        self.address = address or os.environ.get("HOTBED_SERVER") or DEFAULT_ADDRESS
        token = token if token is not None else os.environ.get("HOTBED_TOKEN")
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        if tls or root_certificates is not None:
            credentials = grpc.ssl_channel_credentials(root_certificates=root_certificates)
            self._channel = grpc.secure_channel(self.address, credentials)
        else:
            self._channel = grpc.insecure_channel(self.address)
        self._stub = service_pb2_grpc.SimulationServiceStub(self._channel)
        self.timeout_s = timeout_s

    def close(self) -> None:
        """Closes the channel."""
        self._channel.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _call(self, method, request):
        try:
            return method(request, metadata=self._metadata, timeout=self.timeout_s)
        except grpc.RpcError as error:
            raise HotbedError.from_rpc_error(error) from None

    # --- jobs ---------------------------------------------------------------------------

    def submit(self, case: CaseLike, overrides: Optional[Mapping[str, Any]] = None,
               name: Optional[str] = None, labels: Optional[Mapping[str, Any]] = None,
               request_id: Optional[str] = None) -> service_pb2.Job:
        """Queues a case (dict, file path or CaseSpec, with dotted-path overrides) as a new job.

        name: default the case's name. labels: values are turned into strings. request_id:
        makes retries safe; the same request_id with the same case returns the first job.
        """
        request = service_pb2.SubmitJobRequest(
            case_spec=load_case(case, overrides), name=name or "",
            labels={str(k): str(v) for k, v in (labels or {}).items()},
            request_id=request_id or "")
        return self._call(self._stub.SubmitJob, request)

    def get(self, job_id: str, full: bool = True) -> service_pb2.Job:
        """One job; full=False leaves out its case_spec."""
        view = service_pb2.JOB_VIEW_FULL if full else service_pb2.JOB_VIEW_BASIC
        return self._call(self._stub.GetJob, service_pb2.GetJobRequest(job_id=job_id, view=view))

    def list(self, states: Optional[Iterable[StateLike]] = None,
             labels: Optional[Mapping[str, Any]] = None, page_size: int = 0,
             full: bool = False) -> Iterator[service_pb2.Job]:
        """The caller's jobs, newest first, over every page. states: only these (numbers or
        names such as "SUCCEEDED"); labels: only jobs holding each of these entries."""
        request = service_pb2.ListJobsRequest(
            states=[state_value(s) for s in states or ()],
            label_selector={str(k): str(v) for k, v in (labels or {}).items()},
            page_size=page_size,
            view=service_pb2.JOB_VIEW_FULL if full else service_pb2.JOB_VIEW_BASIC)
        while True:
            response = self._call(self._stub.ListJobs, request)
            yield from response.jobs
            if not response.next_page_token:
                return
            request.page_token = response.next_page_token

    def cancel(self, job_id: str) -> service_pb2.Job:
        """Cancels a job; a RUNNING one may still read RUNNING until its worker stops."""
        return self._call(self._stub.CancelJob, service_pb2.CancelJobRequest(job_id=job_id))

    def delete(self, job_id: str, force: bool = False) -> None:
        """Deletes a job and its artifacts; force: a QUEUED or RUNNING one too."""
        self._call(self._stub.DeleteJob, service_pb2.DeleteJobRequest(job_id=job_id, force=force))

    def validate(self, case: CaseLike,
                 overrides: Optional[Mapping[str, Any]] = None) -> service_pb2.ValidateCaseResponse:
        """Checks a case without queuing it: violations, warnings and the cost estimate."""
        request = service_pb2.ValidateCaseRequest(case_spec=load_case(case, overrides))
        return self._call(self._stub.ValidateCase, request)

    def server_info(self) -> service_pb2.ServerInfo:
        """Version, capabilities, load, throughput and limits of the server."""
        return self._call(self._stub.GetServerInfo, service_pb2.GetServerInfoRequest())

    # --- watching -----------------------------------------------------------------------

    def watch(self, job_id: str, from_seq: int = 0, *, heartbeats: bool = False,
              timeout_s: Optional[float] = None, max_reconnects: int = 20,
              reconnect_delay_s: float = 0.2) -> Iterator[service_pb2.JobEvent]:
        """A job's events from from_seq on, in seq order, ending after the StateChange into a
        terminal state (or at the end of the history of a terminal job).

        A stream lost with UNAVAILABLE is opened again from the last seq + 1 after
        reconnect_delay_s [s] (doubling, at most 5 s), up to max_reconnects times in a row.
        heartbeats: also yield Heartbeat events (they repeat the last seq). timeout_s: overall
        deadline [s]; None: none.
        """
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        next_seq = from_seq
        failures = 0
        while True:
            remaining = None if deadline is None else max(0.0, deadline - time.monotonic())
            request = service_pb2.WatchJobRequest(job_id=job_id, from_seq=next_seq)
            stream = self._stub.WatchJob(request, metadata=self._metadata, timeout=remaining)
            try:
                for event in stream:
                    kind = event.WhichOneof("event")
                    if kind == "heartbeat":
                        if heartbeats:
                            yield event
                        continue
                    failures = 0
                    next_seq = event.seq + 1
                    yield event
                    if kind == "state_change" and event.state_change.to_state in TERMINAL_STATES:
                        stream.cancel()
                        return
                return
            except grpc.RpcError as error:
                if error.code() != grpc.StatusCode.UNAVAILABLE or failures >= max_reconnects:
                    raise HotbedError.from_rpc_error(error) from None
                time.sleep(min(5.0, reconnect_delay_s * 2 ** failures))
                failures += 1
            finally:
                stream.cancel()

    def wait(self, job_id: str, timeout_s: Optional[float] = None) -> int:
        """Blocks until the job is terminal and returns its state (service_pb2.JOB_STATE_*).
        timeout_s: deadline [s]; past it, HotbedError(DEADLINE_EXCEEDED)."""
        for event in self.watch(job_id, timeout_s=timeout_s):
            if (event.WhichOneof("event") == "state_change"
                    and event.state_change.to_state in TERMINAL_STATES):
                return event.state_change.to_state
        return self.get(job_id, full=False).state

    # --- artifacts ----------------------------------------------------------------------

    def fetch(self, job_id: str, directory: Union[str, os.PathLike],
              names: Optional[Sequence[str]] = None, missing_ok: Optional[bool] = None,
              max_reconnects: int = 20) -> dict:
        """Downloads artifacts of a job into `directory` and returns {name: path}.

        names: default every artifact (ARTIFACTS). missing_ok: skip an artifact the job does
        not have (NOT_FOUND, e.g. no checkpoint.h5); default true when names is None. Each
        download goes to NAME.part and resumes from its size, also across calls; the whole file
        is checked against the server's SHA-256 (HotbedError(DATA_LOSS) on a mismatch, the
        partial file removed) before it is renamed to NAME.
        """
        if missing_ok is None:
            missing_ok = names is None
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        fetched = {}
        for name in names or ARTIFACTS:
            try:
                fetched[name] = self._fetch_one(job_id, name, directory, max_reconnects)
            except HotbedError as error:
                if missing_ok and error.code == grpc.StatusCode.NOT_FOUND:
                    continue
                raise
        return fetched

    def _fetch_one(self, job_id: str, name: str, directory: Path, max_reconnects: int) -> Path:
        final = directory / name
        part = directory / (name + ".part")
        failures = 0
        total_size, sha256 = None, None
        with open(part, "r+b" if part.exists() else "w+b") as out:
            out.seek(0, os.SEEK_END)
            while True:
                offset = out.tell()
                if total_size is not None and offset > total_size:
                    out.truncate(0)
                    offset = 0
                request = service_pb2.FetchArtifactRequest(job_id=job_id, name=name,
                                                           offset=offset)
                stream = self._stub.FetchArtifact(request, metadata=self._metadata)
                try:
                    for chunk in stream:
                        if chunk.offset != out.tell():
                            raise HotbedError(grpc.StatusCode.DATA_LOSS,
                                              f"{name}: chunk at {chunk.offset}, expected "
                                              f"{out.tell()}")
                        total_size, sha256 = chunk.total_size, chunk.sha256
                        out.write(chunk.data)
                        failures = 0
                    break
                except grpc.RpcError as error:
                    code = error.code()
                    if code == grpc.StatusCode.OUT_OF_RANGE and offset > 0:
                        out.truncate(0)  # a stale .part longer than the artifact: start over
                        out.seek(0)
                        continue
                    if code != grpc.StatusCode.UNAVAILABLE or failures >= max_reconnects:
                        raise HotbedError.from_rpc_error(error) from None
                    time.sleep(min(5.0, 0.2 * 2 ** failures))
                    failures += 1
                finally:
                    stream.cancel()
        digest = hashlib.sha256()
        with open(part, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
        size = part.stat().st_size
        if size != total_size or digest.hexdigest() != sha256:
            part.unlink()
            raise HotbedError(grpc.StatusCode.DATA_LOSS,
                              f"{name}: {size} bytes with SHA-256 {digest.hexdigest()}, the "
                              f"server has {total_size} bytes with {sha256}")
        os.replace(part, final)
        return final
