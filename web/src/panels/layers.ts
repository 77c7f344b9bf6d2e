// Layer toggles (true walls, occupancy map, frontier heat, each path, trail, IR cones, estimate)
// and the legend.
import { h } from "../ui/dom";
import { byId } from "../ui/dom";

/** Layers that start switched off. */
const OFF_AT_START = ["frontier"];

export class LayerToggles {
  private mask = 0;

  constructor(layers: [string, number][], onChange: () => void) {
    const box = byId("layers");
    for (const [name, bit] of layers) {
      const input = h("input", { type: "checkbox", "data-testid": `layer-${name}` });
      // The frontier heat is an opt-in overlay (it hides the map under it).
      input.checked = !OFF_AT_START.includes(name);
      if (input.checked) this.mask |= bit;
      input.addEventListener("change", () => {
        this.mask = input.checked ? this.mask | bit : this.mask & ~bit;
        onChange();
      });
      box.append(h("label", {}, input, ` ${name}`));
    }
  }

  get bits(): number {
    return this.mask;
  }
}

export function fillLegend(entries: [string, string][]): void {
  const ul = byId("legend");
  ul.replaceChildren(
    ...entries.map(([name, css]) => {
      const sw = h("span", { class: "swatch" });
      sw.style.background = css;
      return h("li", {}, sw, ` ${name}`);
    }),
  );
}
