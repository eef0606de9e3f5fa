// Loaded before the widget manager (see nb_ipywidgets_js in _config.yml).
//
// 1. Tell require.js where the widget manager lives, so that the fonts it loads (webpack's
//    public path comes from this module path) resolve inside the site's own _static/widgets/
//    folder from any page depth, never from a CDN.
// 2. The widget manager typesets labels with the MathJax 2 call MathJax.Hub.Queue(...), but the
//    book serves MathJax 3. Give every object assigned to window.MathJax a small Hub.Queue that
//    forwards to MathJax 3's typesetPromise once MathJax has started.
(function () {
  var src = document.currentScript && document.currentScript.src;
  if (src && typeof require !== "undefined") {
    var base = src.slice(0, src.lastIndexOf("/"));
    require.config({ paths: { "@jupyter-widgets/html-manager/dist": base } });
  }

  function attachHub(m) {
    if (m && typeof m === "object" && !m.Hub) {
      m.Hub = {
        Queue: function (job) {
          var el = job && job[2];
          var M = window.MathJax;
          if (!M || !M.startup || !M.startup.promise || !M.typesetPromise) { return; }
          M.startup.promise.then(function () { return M.typesetPromise(el ? [el] : undefined); });
        }
      };
    }
    return m;
  }
  var current = attachHub(window.MathJax || {});
  Object.defineProperty(window, "MathJax", {
    configurable: true,
    get: function () { return current; },
    set: function (value) { current = attachHub(value); }
  });
})();
