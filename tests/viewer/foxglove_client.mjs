// SPDX-License-Identifier: Apache-2.0
// A Foxglove WebSocket client (the npm package @foxglove/ws-protocol, pinned in package.json)
// that subscribes to igmpc-viewer's /igmpc/uav_poses and /igmpc/target_estimates channels and
// checks that every step 0..STEPS arrives on both, each with every UAV's pose.
// Usage: node foxglove_client.mjs URL STEPS UAVS TIMEOUT_SECONDS
// Prints "subscribed" once both subscriptions are made, then one summary line; exits 0 when
// every step arrived on both channels, 1 on timeout or a malformed message, 2 on bad arguments.
import foxglove from "@foxglove/ws-protocol";  // CommonJS: no named exports
import WebSocket from "ws";

const { FoxgloveClient } = foxglove;

const [url, stepsText, uavsText, timeoutText] = process.argv.slice(2);
const steps = Number(stepsText), uavs = Number(uavsText), timeoutSeconds = Number(timeoutText);
if (!url || !(steps >= 0) || !(uavs >= 1) || !(timeoutSeconds > 0)) {
  console.error("usage: node foxglove_client.mjs URL STEPS UAVS TIMEOUT_SECONDS");
  process.exit(2);
}
const wanted = ["/igmpc/uav_poses", "/igmpc/target_estimates"];
const seen = new Map(wanted.map((topic) => [topic, new Set()]));
const topicOf = new Map();  // subscription id -> topic
const decoder = new TextDecoder();

function missing(topic) {
  const out = [];
  for (let step = 0; step <= steps; ++step) if (!seen.get(topic).has(step)) out.push(step);
  return out;
}

function finish(code, message) {
  console.log(message);
  process.exit(code);
}

const client = new FoxgloveClient({
  ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
});
client.on("error", (error) => console.error(`foxglove client: ${error}`));
client.on("close", () => {
  const gaps = wanted.map((topic) => `${topic} missing ${missing(topic).length}`).join(", ");
  finish(wanted.every((topic) => missing(topic).length === 0) ? 0 : 1, `closed: ${gaps}`);
});
client.on("advertise", (channels) => {
  for (const topic of wanted) {
    const channel = channels.find((c) => c.topic === topic);
    if (!channel) finish(1, `not advertised: ${topic}`);
    if (channel.encoding !== "json" || channel.schemaEncoding !== "jsonschema") {
      finish(1, `${topic}: encoding ${channel.encoding}, schema ${channel.schemaEncoding}`);
    }
    JSON.parse(channel.schema);  // a schema that does not parse fails here
    topicOf.set(client.subscribe(channel.id), topic);
  }
  console.log("subscribed");
});
client.on("message", ({ subscriptionId, data }) => {
  const topic = topicOf.get(subscriptionId);
  if (!topic) return;
  const message = JSON.parse(decoder.decode(data));
  if (typeof message.step !== "number") finish(1, `${topic}: a message without a step`);
  if (topic === "/igmpc/uav_poses") {
    if (message.uavs.length !== uavs) finish(1, `step ${message.step}: ${message.uavs.length} poses`);
    for (const uav of message.uavs) {
      if (!Number.isFinite(uav.x) || !Number.isFinite(uav.y)) finish(1, `step ${message.step}: bad pose`);
    }
  } else if (!Array.isArray(message.targets)) {
    finish(1, `step ${message.step}: no targets array`);
  }
  seen.get(topic).add(message.step);
  if (wanted.every((t) => missing(t).length === 0)) {
    finish(0, `every step 0..${steps} on ${wanted.join(" and ")}`);
  }
});
setTimeout(() => {
  const gaps = wanted.map((topic) => `${topic} missing steps [${missing(topic).join(",")}]`);
  finish(1, `timeout after ${timeoutSeconds} s: ${gaps.join("; ")}`);
}, timeoutSeconds * 1000);
