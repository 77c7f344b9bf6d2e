// The error banner (data-testid="error"): visible while there is a message to show.
import { byId, setText } from "./dom";

export class Banner {
  private readonly box = byId("error");
  private readonly text = byId("error-text");

  constructor() {
    byId("error-close").addEventListener("click", () => this.clear());
  }

  show(message: string): void {
    setText(this.text, message);
    this.box.hidden = false;
  }

  clear(): void {
    this.box.hidden = true;
    setText(this.text, "");
  }

  get message(): string | null {
    return this.box.hidden ? null : this.text.textContent;
  }
}
