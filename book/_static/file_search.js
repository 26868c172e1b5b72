/* brakelab: search in a book opened from a file (file://).
 *
 * Sphinx's search finds pages from searchindex.js (a script, which loads from a file),
 * then fetches every page it found to show a snippet; a browser refuses fetch() over
 * file:// (a CORS error in the console, no snippet). Opened from a file, the results are
 * listed without snippets (no request is made) and the search page says how to serve
 * the book to get them.
 */
(function () {
  if (window.location.protocol !== "file:") return;
  if (typeof DOCUMENTATION_OPTIONS !== "undefined") {
    DOCUMENTATION_OPTIONS.SHOW_SEARCH_SUMMARY = false;
  }
  document.addEventListener("DOMContentLoaded", function () {
    var results = document.getElementById("search-results");
    if (!results) return;
    var note = document.createElement("p");
    note.className = "bl-file-search";
    note.innerHTML =
      "This book is opened from a file, so the results below are listed without " +
      "snippets. For snippets, serve it on this machine: <code>python -m http.server " +
      "--bind 127.0.0.1 --directory book/_build/html</code>, then open " +
      "<code>http://127.0.0.1:8000/</code>.";
    results.parentNode.insertBefore(note, results);
  });
})();
