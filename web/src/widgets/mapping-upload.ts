// A control that brings the user's own image into a mapping widget (the surroundings of an
// environment map): the file is read in the page, handed to the core as base64, and tried on a
// small render first. The core decodes it under its limits (size in bytes and pixels, PNG, JPEG
// or Radiance HDR); a file it refuses is named with the core's reason beside the control, and
// the widget keeps what it showed before.

/** Files above this are refused in the page already: the image travels in the widget's state
 * (and so in the link), which should stay small. */
export const MAX_UPLOAD_BYTES = 512 * 1024;

/** The base64 payload of a data URL (`data:image/png;base64,....`). */
function payload(dataUrl: string): string {
  const comma = dataUrl.indexOf(',');
  return comma < 0 ? '' : dataUrl.slice(comma + 1);
}

/**
 * `try_(source)` renders a small picture with the source in place (its promise rejects with the
 * core's message when the core refuses the image); `use(source)` puts it into the widget.
 */
export function uploadControl(
  key: string,
  label: string,
  try_: (source: unknown) => Promise<unknown>,
  use: (source: unknown) => void,
): HTMLElement {
  const el = document.createElement('div');
  el.className = 'control mp-upload';
  const id = `upload-${key.replace(/\W/g, '-')}-${Math.random().toString(36).slice(2, 8)}`;
  el.innerHTML = `<label for="${id}">${label}</label>
    <input id="${id}" type="file" accept="image/png,image/jpeg,.hdr,.png,.jpg,.jpeg" data-param="${key}:upload">
    <p class="mp-upload-note" data-role="upload-note" role="status"></p>`;
  const input = el.querySelector('input')!;
  const note = el.querySelector<HTMLElement>('[data-role=upload-note]')!;
  const say = (text: string, bad: boolean) => {
    note.textContent = text;
    note.dataset.bad = String(bad);
  };
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    if (file.size > MAX_UPLOAD_BYTES) {
      say(`“${file.name}” is ${(file.size / 1024).toFixed(0)} KB; images up to ${MAX_UPLOAD_BYTES / 1024} KB are taken. Nothing was changed.`, true);
      return;
    }
    say(`reading “${file.name}”…`, false);
    const data = await new Promise<string>((done, fail) => {
      const reader = new FileReader();
      reader.onload = () => done(payload(String(reader.result)));
      reader.onerror = () => fail(reader.error ?? new Error('the file could not be read'));
      reader.readAsDataURL(file);
    }).catch((e: unknown) => {
      say(`“${file.name}” could not be read (${e instanceof Error ? e.message : String(e)}). Nothing was changed.`, true);
      return null;
    });
    if (data === null) return;
    const source = { type: 'upload', data };
    try {
      await try_(source);
    } catch (e) {
      say(`“${file.name}” was not taken: ${e instanceof Error ? e.message : String(e)}. Nothing was changed.`, true);
      return;
    }
    say(`showing “${file.name}”`, false);
    use(source);
  });
  return el;
}
