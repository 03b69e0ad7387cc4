// SPDX-License-Identifier: Apache-2.0
// A Foxglove WebSocket client (the npm package @foxglove/ws-protocol, pinned in package.json)
// that subscribes to igmpc-viewer's /igmpc/uav_poses, /igmpc/target_estimates and /igmpc/scene
// channels and checks that every step 0..STEPS arrives on all three: the poses with every UAV's
// pose, the scene (foxglove.SceneUpdate) with one entity per UAV and one per target of the
// step's estimate, each in the frame "world".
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
const wanted = ["/igmpc/uav_poses", "/igmpc/target_estimates", "/igmpc/scene"];
const schemaNames = { "/igmpc/scene": "foxglove.SceneUpdate" };
const targetsOfStep = new Map();  // step -> targets in its /igmpc/target_estimates message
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
    const schema = JSON.parse(channel.schema);  // a schema that does not parse fails here
    const name = schemaNames[topic];
    if (name && (channel.schemaName !== name || schema.title !== name)) {
      finish(1, `${topic}: schema ${channel.schemaName} titled ${schema.title}, expected ${name}`);
    }
  }
  // Subscribed together, after every check: the viewer's replay starts at the first listener.
  for (const topic of wanted) {
    topicOf.set(client.subscribe(channels.find((c) => c.topic === topic).id), topic);
  }
  console.log("subscribed");
});
// The step of a scene: every entity's metadata says it.
function sceneStep(scene) {
  const steps = new Set(scene.entities.map(
      (entity) => Number((entity.metadata.find((pair) => pair.key === "step") || {}).value)));
  if (steps.size !== 1) finish(1, `a scene of ${steps.size} steps: ${[...steps]}`);
  return [...steps][0];
}

function checkScene(scene) {
  if (!Array.isArray(scene.entities) || !Array.isArray(scene.deletions)) {
    finish(1, "a scene without entities or deletions");
  }
  const step = sceneStep(scene);
  for (const entity of scene.entities) {
    if (entity.frame_id !== "world") finish(1, `step ${step}: ${entity.id} in ${entity.frame_id}`);
  }
  const count = (prefix) => scene.entities.filter((entity) => entity.id.startsWith(prefix)).length;
  if (count("uav/") !== uavs) finish(1, `step ${step}: ${count("uav/")} UAV entities`);
  // The scene of a step follows its estimates on the same connection.
  if (!targetsOfStep.has(step)) finish(1, `step ${step}: the scene came before its estimates`);
  if (count("target/") !== targetsOfStep.get(step)) {
    finish(1, `step ${step}: ${count("target/")} target entities, ${targetsOfStep.get(step)} targets`);
  }
  return step;
}

client.on("message", ({ subscriptionId, data }) => {
  const topic = topicOf.get(subscriptionId);
  if (!topic) return;
  const message = JSON.parse(decoder.decode(data));
  if (topic === "/igmpc/scene") message.step = checkScene(message);
  if (typeof message.step !== "number") finish(1, `${topic}: a message without a step`);
  if (topic === "/igmpc/uav_poses") {
    if (message.uavs.length !== uavs) finish(1, `step ${message.step}: ${message.uavs.length} poses`);
    for (const uav of message.uavs) {
      if (!Number.isFinite(uav.x) || !Number.isFinite(uav.y)) finish(1, `step ${message.step}: bad pose`);
    }
  } else if (topic === "/igmpc/target_estimates") {
    if (!Array.isArray(message.targets)) finish(1, `step ${message.step}: no targets array`);
    targetsOfStep.set(message.step, message.targets.length);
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
