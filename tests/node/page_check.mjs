// Opens a page in headless Chromium and reads its DOM twice, through the DevTools
// protocol (the `ws` package speaks it), so a test can see values change on a live page.
//
// Usage: node page_check.mjs URL --ids a,b,c [--ready-id ID] [--wait-s 3] [--gap-s 2] [--screenshot FILE]
// Prints "DOM1 {json}" and "DOM2 {json}" (textContent of each id), --gap-s apart, the
// first --wait-s after the element --ready-id first shows something other than "-"
// (at most 90 s; a slow browser start does not count). Exits 1 on any problem.
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import WebSocket from "ws";

function parseArgs(argv) {
  const o = { url: argv[0], ids: [], waitS: 3, gapS: 2, screenshot: null, readyId: null };
  for (let i = 1; i < argv.length; i++) {
    if (argv[i] === "--ids") o.ids = argv[++i].split(",");
    else if (argv[i] === "--wait-s") o.waitS = Number(argv[++i]);
    else if (argv[i] === "--gap-s") o.gapS = Number(argv[++i]);
    else if (argv[i] === "--screenshot") o.screenshot = argv[++i];
    else if (argv[i] === "--ready-id") o.readyId = argv[++i];
    else throw new Error(`unknown option ${argv[i]}`);
  }
  if (!o.url || !o.ids.length) throw new Error("usage: node page_check.mjs URL --ids a,b [--wait-s S] [--gap-s S]");
  return o;
}

const sleep = (s) => new Promise((r) => setTimeout(r, s * 1000));

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "tf-chromium-"));
  const browser = spawn("chromium", ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--no-first-run", `--user-data-dir=${profile}`, "--remote-debugging-port=0", "about:blank"],
    { stdio: ["ignore", "ignore", "pipe"], detached: true });  // its own process group: all of it ends below
  const exited = new Promise((resolve) => browser.on("exit", resolve));
  // The profile goes once the browser has exited (it writes there until then).
  const cleanup = async () => {
    try { process.kill(-browser.pid, "SIGKILL"); } catch { /* already gone */ }
    await exited;
    await sleep(0.2);  // its helper processes were in the group too; let the kernel reap them
    try {
      fs.rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
    } catch (e) {
      process.stderr.write(`page_check: warning: could not remove ${profile}: ${e.message}\n`);
    }
  };
  try {
    const endpoint = await new Promise((resolve, reject) => {
      let text = "";
      const timer = setTimeout(() => reject(new Error(`chromium did not start:\n${text}`)), 60000);
      browser.stderr.on("data", (d) => {
        text += d;
        const m = text.match(/DevTools listening on (ws:\/\/\S+)/);
        if (m) { clearTimeout(timer); resolve(m[1]); }
      });
      browser.on("exit", (code) => reject(new Error(`chromium exited (${code}):\n${text}`)));
    });
    const ws = new WebSocket(endpoint, { perMessageDeflate: false });
    await new Promise((resolve, reject) => { ws.on("open", resolve); ws.on("error", reject); });
    let nextId = 1;
    const pending = new Map();
    ws.on("message", (raw) => {
      const msg = JSON.parse(raw.toString());
      if (msg.id && pending.has(msg.id)) {
        const { resolve, reject } = pending.get(msg.id);
        pending.delete(msg.id);
        if (msg.error) reject(new Error(`${msg.error.message}`)); else resolve(msg.result);
      }
    });
    const send = (method, params = {}, sessionId) => new Promise((resolve, reject) => {
      const id = nextId++;
      pending.set(id, { resolve, reject });
      ws.send(JSON.stringify(sessionId ? { id, method, params, sessionId } : { id, method, params }));
    });
    const { targetId } = await send("Target.createTarget", { url: o.url });
    const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
    const read = async () => {
      const expression = `JSON.stringify(Object.fromEntries(${JSON.stringify(o.ids)}.map(
          (id) => [id, document.getElementById(id) ? document.getElementById(id).textContent : null])))`;
      const r = await send("Runtime.evaluate", { expression, returnByValue: true }, sessionId);
      return r.result.value;
    };
    if (o.readyId) {
      const ready = `(document.getElementById(${JSON.stringify(o.readyId)}) || {}).textContent`;
      for (let waited = 0; ; waited += 0.2) {
        const r = await send("Runtime.evaluate", { expression: ready, returnByValue: true }, sessionId);
        if (r.result.value && r.result.value !== "-") break;
        if (waited > 90) throw new Error(`#${o.readyId} still shows nothing after 90 s: ${await read()}`);
        await sleep(0.2);
      }
    }
    await sleep(o.waitS);
    process.stdout.write(`DOM1 ${await read()}\n`);
    await sleep(o.gapS);
    process.stdout.write(`DOM2 ${await read()}\n`);
    if (o.screenshot) {
      const shot = await send("Page.captureScreenshot", { format: "png" }, sessionId);
      fs.writeFileSync(o.screenshot, Buffer.from(shot.data, "base64"));
    }
    ws.close();
  } finally {
    await cleanup();
  }
}

main().catch((error) => {
  process.stderr.write(`page_check: ${error.stack ?? error}\n`);
  process.exit(1);
});
