// Tell require.js where the widget manager lives, so that the fonts it loads
// (webpack's public path comes from this module path) resolve inside the site's
// own _static/widgets/ folder from any page depth, never from a CDN.
(function () {
  var src = document.currentScript && document.currentScript.src;
  if (!src || typeof require === "undefined") { return; }
  var base = src.slice(0, src.lastIndexOf("/") + 1);
  require.config({ paths: { "@jupyter-widgets/html-manager/dist": base.slice(0, -1) } });
})();
