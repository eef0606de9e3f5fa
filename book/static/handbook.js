/* Reader-facing fixes of the handbook's pages (loaded on every page).

   1. Navigation toggles. pydata-sphinx-theme 0.17.1 wires its mobile dialog to the *first*
      `.primary-toggle` of the page (document.querySelector), which with sphinx-book-theme 1.3 is
      the hidden header button; the visible ☰ in the book's header bar gets no handler, so on a phone
      it never opens the navigation (and on a wide screen it does not collapse the sidebar).
      Forward clicks on every other toggle to the wired one, which opens the dialog on narrow
      screens and collapses the sidebar on wide ones. Same for the secondary (contents) toggle. */
(function () {
  function forward(selector) {
    const all = Array.from(document.querySelectorAll(selector));
    if (all.length < 2) return;
    const wired = all[0];
    all.slice(1).forEach((btn) => {
      btn.addEventListener("click", (event) => {
        event.preventDefault();
        event.stopImmediatePropagation();
        btn.blur();
        wired.click();
      }, true);
    });
  }
  function init() {
    forward(".primary-toggle");
    forward(".secondary-toggle");
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", init);
  else init();
})();

/* 2. On a phone, whatever is wider than the column.
      - Printed outputs and tables of cell outputs: their text is shrunk step by step, down to 9 px,
        until they fit; printed text still wider then wraps its lines (class hb-wrap).
      - Tables of the text (errata, markdown tables) with four columns or more, or wider than the
        column, and tables of outputs (pandas) still wider than the column once shrunk: each row
        becomes a card (CSS class hb-reflow, labels from the header rows). The package's result
        tables (class hb-table) are cards on a phone by CSS alone.
      - What is still wider (an equation MathJax cannot break, a very wide output) scrolls inside its
        box, and gets the scroll cue: the class hb-scrolls (edge shadows, handbook.css) and a one-line
        hint below it.
      Run after MathJax has typeset and the widgets have rendered, and again on resize. */
(function () {
  const PHONE = 600;
  const MIN_PX = 9;
  const column = (e) => (e.parentElement ? e.parentElement.clientWidth : 0);

  function fitText(e) {
    if (e.dataset.hbFit === undefined) e.dataset.hbFit = getComputedStyle(e).fontSize;
    e.style.fontSize = "";
    let size = parseFloat(getComputedStyle(e).fontSize);
    const box = column(e);
    e.classList.remove("hb-wrap");
    while (box > 0 && e.scrollWidth > box + 1 && size > MIN_PX) {
      size = Math.max(MIN_PX, size - 0.5);
      e.style.fontSize = size + "px";
    }
    // printed text still wider at 9 px (lines of prose, not a table): its lines wrap
    if (e.tagName === "PRE" && box > 0 && e.scrollWidth > box + 1) e.classList.add("hb-wrap");
  }

  function reflow(t) {
    // a column's label: its first non-empty header cell (pandas puts the index names on a second row)
    const rows = t.tHead ? [...t.tHead.rows] : [];
    const head = rows.length ? [...rows[0].cells].map((c, k) => {
      for (const r of rows) { const x = r.cells[k] && r.cells[k].innerText.trim(); if (x) return x; }
      return "";
    }) : [];
    if (!head.length) return false;
    for (const row of t.tBodies[0] ? t.tBodies[0].rows : []) {
      [...row.cells].forEach((c, k) => { if (head[k]) c.setAttribute("data-label", head[k]); });
    }
    t.classList.add("hb-reflow");
    return true;
  }

  function cue(box, on) {
    box.classList.toggle("hb-scrolls", on);
    const next = box.nextElementSibling;
    const has = next && next.classList && next.classList.contains("hb-scroll-hint");
    if (on && !has) {
      const hint = document.createElement("span");
      hint.className = "hb-scroll-hint";
      hint.setAttribute("aria-hidden", "true");
      box.after(hint);
    } else if (!on && has) {
      next.remove();
    }
  }

  function scroller(e) {
    // the element whose box scrolls: an equation's container, a pre, an output's HTML area
    if (e.matches("mjx-container")) return e;
    const out = e.closest(".output.text_html, .pst-scrollable-table-container, .table-wrapper");
    return out || e;
  }

  function run() {
    const art = document.querySelector("article.bd-article");
    if (!art) return;
    const phone = window.innerWidth <= PHONE;
    art.querySelectorAll(".cell_output pre, .cell_output table").forEach((e) => {
      if (e.closest(".hb-explorer .hb-numbers")) return;
      if (phone) fitText(e);
      else if (e.dataset.hbFit !== undefined) { e.style.fontSize = ""; e.classList.remove("hb-wrap"); }
    });
    art.querySelectorAll("table").forEach((t) => {
      if (t.classList.contains("hb-table") || t.closest(".hb-explorer .hb-numbers")) return;  // reflowed by CSS
      const cols = t.rows.length ? t.rows[0].cells.length : 0;
      // a table of the text with four columns or more; a table of an output (pandas) still too wide
      const wide = t.scrollWidth > column(t) + 1 || t.getBoundingClientRect().width > column(t) + 1;
      if (phone && (t.closest(".cell_output") ? wide : (cols >= 4 || wide))) reflow(t);
    });
    art.querySelectorAll('mjx-container[display="true"], .cell_output pre, .cell_output table, table').forEach((e) => {
      if (e.offsetParent === null) return;
      const box = scroller(e);
      cue(box, box.scrollWidth > box.clientWidth + 1);
    });
    // a vector drawing kept at its size on a phone (handbook.css) scrolls in its figure
    art.querySelectorAll('img[src$=".svg"]').forEach((img) => {
      const box = img.parentElement;
      if (box && img.offsetParent !== null) cue(box, phone && box.scrollWidth > box.clientWidth + 1);
    });
  }

  let timer = null;
  const later = (ms) => { clearTimeout(timer); timer = setTimeout(run, ms); };
  function init() {
    run();
    const M = window.MathJax;
    if (M && M.startup && M.startup.promise) M.startup.promise.then(() => later(50));
    [800, 2500, 6000].forEach((ms) => setTimeout(run, ms));  // after the widgets have rendered
    window.addEventListener("resize", () => later(150));
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", init);
  else init();
})();

/* 3. Figures on a phone: a figure drawn for the desktop column is shown at about half its pixels on
      a 390 px phone, where its tick labels and legends measure 6-8 px. Tapping it opens it full screen
      at its own pixel size (text at 100 %, 14-16 px), to scroll across; a tap, the close button or
      Escape closes it. */
(function () {
  const PHONE = 600;
  function open(img) {
    const box = document.createElement("div");
    box.className = "hb-zoom";
    box.setAttribute("role", "dialog");
    box.setAttribute("aria-label", "Figure at full size");
    const close = document.createElement("button");
    close.className = "hb-zoom-close";
    close.type = "button";
    close.textContent = "\u00d7 close";
    const big = document.createElement("img");
    big.src = img.currentSrc || img.src;
    big.alt = img.alt || "";
    big.style.width = img.naturalWidth + "px";
    box.append(close, big);
    const done = () => { box.remove(); document.removeEventListener("keydown", esc); };
    const esc = (e) => { if (e.key === "Escape") done(); };
    close.addEventListener("click", done);
    big.addEventListener("click", done);
    document.addEventListener("keydown", esc);
    document.body.appendChild(box);
  }
  function zoomable(img) {  // a shown image drawn at less than its pixels (not a hidden twin of it)
    const shown = img.getBoundingClientRect().width;
    return img.offsetParent !== null && shown > 0 && img.naturalWidth > shown * 1.15;
  }
  document.addEventListener("click", (event) => {
    const img = event.target.closest && event.target.closest("article .cell_output img, article figure img");
    if (!img || window.innerWidth > PHONE || !zoomable(img) || img.closest(".hb-zoom")) return;
    event.preventDefault();
    open(img);
  });
  function mark() {
    document.querySelectorAll("article .cell_output img, article figure img").forEach((img) => {
      img.classList.toggle("hb-zoomable", window.innerWidth <= PHONE && zoomable(img));
    });
  }
  // the explorers' images arrive with the widgets, and change with their sliders
  window.addEventListener("load", mark);
  window.addEventListener("resize", mark);
  [800, 2500, 6000].forEach((ms) => setTimeout(mark, ms));
  ["input", "keyup", "pointerup"].forEach((kind) => document.addEventListener(kind, () => setTimeout(mark, 100)));
})();
