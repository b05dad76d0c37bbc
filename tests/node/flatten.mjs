// Decoded messages as one comparable text: fields flattened to path=value, numbers in
// JavaScript's shortest round-trip form. Shared by the MCAP reader and the live client,
// so a live message and its recording compare as strings.
export function flatten(value, path, out) {
  if (value instanceof Uint8Array || value instanceof Float64Array || Array.isArray(value) ||
      ArrayBuffer.isView(value)) {
    for (let i = 0; i < value.length; i++) flatten(value[i], `${path}[${i}]`, out);
  } else if (value !== null && typeof value === "object") {
    for (const [key, v] of Object.entries(value)) flatten(v, path ? `${path}.${key}` : key, out);
  } else {
    out.push(`${path}=${String(value)}`);
  }
}
