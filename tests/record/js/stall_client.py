#!/usr/bin/env python3
"""A stuck foxglove.websocket.v1 client for the dashboard's slow-client test.

    stall_client.py URL READY_FILE

Connects with a fixed 4 KB receive buffer (SO_RCVBUF set before the connect: the kernel
then neither grows it nor lets a paused reader absorb megabytes, as Linux's autotuning did
for the Node client, up to tcp_rmem's 32 MB), subscribes to every advertised channel, reads
until a camera frame has come, then stops reading, writes READY_FILE and waits to be killed.
Only what that needs of RFC 6455 is here (the test's own client; the dashboard uses
websocketpp): the upgrade, unmasked server frames, masked client text frames.
"""
import base64
import json
import os
import socket
import struct
import sys
import time
import urllib.parse


def read_exact(sock, n):
    data = b""
    while len(data) < n:
        chunk = sock.recv(n - len(data))
        if not chunk:
            raise ConnectionError("the server closed the connection")
        data += chunk
    return data


def read_frame(sock):
    """(opcode, payload) of the next server frame (the server does not fragment)."""
    b0, b1 = read_exact(sock, 2)
    length = b1 & 0x7F
    if length == 126:
        length = struct.unpack(">H", read_exact(sock, 2))[0]
    elif length == 127:
        length = struct.unpack(">Q", read_exact(sock, 8))[0]
    return b0 & 0x0F, read_exact(sock, length)


def send_text(sock, text):
    payload = text.encode()
    mask = os.urandom(4)
    header = bytes([0x81])
    if len(payload) < 126:
        header += bytes([0x80 | len(payload)])
    else:
        header += bytes([0x80 | 126]) + struct.pack(">H", len(payload))
    masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
    sock.sendall(header + mask + masked)


def main():
    url, ready = sys.argv[1], sys.argv[2]
    parts = urllib.parse.urlparse(url)
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.connect((parts.hostname, parts.port))
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall(
        (f"GET / HTTP/1.1\r\nHost: {parts.hostname}:{parts.port}\r\nUpgrade: websocket\r\n"
         f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
         "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n").encode())
    response = b""
    while b"\r\n\r\n" not in response:
        response += read_exact(sock, 1)
    if b" 101 " not in response.split(b"\r\n", 1)[0]:
        raise ConnectionError(f"no upgrade: {response[:80]!r}")
    topics = {}  # subscription id -> topic
    received = 0
    while True:
        opcode, payload = read_frame(sock)
        if opcode == 0x1:  # text: serverInfo, advertise, status
            message = json.loads(payload)
            if message.get("op") == "advertise":
                subscriptions = []
                for channel in message["channels"]:
                    sub_id = len(topics) + 1
                    topics[sub_id] = channel["topic"]
                    subscriptions.append({"id": sub_id, "channelId": channel["id"]})
                send_text(sock, json.dumps({"op": "subscribe", "subscriptions": subscriptions}))
        elif opcode == 0x2 and payload[:1] == b"\x01":  # binary: message data
            received += 1
            sub_id = struct.unpack("<I", payload[1:5])[0]
            if received >= 50 and topics.get(sub_id, "").endswith("/camera/compressed"):
                break
        elif opcode == 0x8:
            raise ConnectionError("the server closed the connection")
    with open(ready, "w") as out:
        out.write(f"stalled after {received} messages\n")
    while True:  # stuck: never reads again
        time.sleep(1)


if __name__ == "__main__":
    main()
