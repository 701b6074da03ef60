# json-schema.jq: the shape of every --json document avanim prints, as
# avanim(5) describes it under JSON. Run as
#   jq -r --arg kind KIND -f tests/json-schema.jq FILE
# It prints one line per violation and nothing when the document fits.
# KIND names the command: list, list-sets, list-faces, list-runs,
# list-evals, list-exports, show-set, show-face, show-run, show-eval,
# show-cv, show-sync, show-export, train, eval, eval-sync (eval --sync),
# cv, compare, render, animate.

def int: type == "number" and . == floor;
def str_or_null: . == null or type == "string";
def num_or_null: . == null or type == "number";

# The one rule for hidden layers: a list of positive integers, null for
# ridge (which has none).
def hidden: . == null or (type == "array" and length > 0 and
    all(.[]; int and . > 0));

# Checks on the object at hand; each yields a message when it fails.
def need(key; test): if type == "object" and has(key) and (.[key] | test)
    then empty else "\(key): \(if type == "object" then .[key] else . end
    | tojson | .[0:80]) does not fit" end;
def each(where; checks): if (where | type) == "array"
    then (where | to_entries[] | .key as $i | .value | checks
        | "[\($i)] \(.)")
    else "not a list: \(where | tojson | .[0:80])" end;

# Networks are numbered from 1, in order, as the tables number them.
def numbered: if [.[].net] == [range(1; length + 1)] then empty
    else "networks numbered \([.[].net] | tojson), not 1..\(length)" end;

def rmse: type == "object" and has("w") and has("h1") and has("h2") and
    has("all") and ([.w, .h1, .h2, .all] | all(num_or_null));
# A listed sync score's overall figures, each a number or null.
def sync_figures: type == "object" and
    ([.coherence, .z, .p, .lag_ms, .null_mean] | all(num_or_null)) and
    (keys == ["coherence", "lag_ms", "null_mean", "p", "z"]);
def config: type == "object" and (.hidden | hidden) and
    (.algo | type == "string") and ((.algo == "ridge") == (.hidden == null));

def set_row: need("name"; type == "string"), need("frames"; int),
    need("utterances"; int), need("created"; type == "string");
def face_row: need("name"; type == "string"), need("width"; int),
    need("height"; int), need("vertices"; int), need("triangles"; int);
def run_row: (.algo == "ridge") as $ridge | need("name"; type == "string"), need("status"; type == "string"),
    need("algo"; type == "string"), need("hidden"; hidden),
    need("nets"; int),
    # ridge alone is solved at once: its epochs null, as its hidden
    need("epochs"; if $ridge then . == null else int end),
    need("best_valid_mse"; num_or_null),
    (if (.algo == "ridge") == (.hidden == null) then empty
     else "hidden \(.hidden | tojson) with algo \(.algo)" end);
def eval_row: need("name"; type == "string" and startswith("eval-")),
    need("kind"; . == "eval" or . == "cv" or . == "sync"),
    need("run"; str_or_null),
    need("set"; str_or_null), need("frames"; int), need("rmse"; rmse),
    need("shift_ms"; num_or_null),
    (if .kind == "sync" then need("track"; type == "string"),
         need("sync"; sync_figures)
     else need("track"; . == null), need("sync"; . == null) end);
def export_row: need("name"; type == "string" and startswith("export-")),
    need("status"; type == "string"), need("format"; type == "string"),
    need("frames"; int), need("face"; str_or_null), need("path"; str_or_null);

def report: need("frames"; int), need("overall"; type == "object"),
    (.overall | need("rmse"; rmse)), need("neutral"; type == "object"),
    each(.digits; need("label"; type == "string"), need("rmse"; rmse));
def net_rows(key): each(.[key]; need("net"; int), need("epochs"; int),
    need("best_epoch"; int), need("best_valid_mse"; num_or_null)),
    (.[key] | numbered);

def check($kind):
  if $kind == "list" then
    (if type == "object" and (keys == ["evals", "exports", "faces", "runs",
        "sets"]) then empty else "list: keys \(keys? | tojson)" end),
    each(.sets; set_row), each(.faces; face_row), each(.runs; run_row),
    each(.evals; eval_row), each(.exports; export_row)
  elif $kind == "list-sets" then each(.; set_row)
  elif $kind == "list-faces" then each(.; face_row)
  elif $kind == "list-runs" then each(.; run_row)
  elif $kind == "list-evals" then each(.; eval_row)
  elif $kind == "list-exports" then each(.; export_row)
  elif $kind == "show-set" then need("kind"; . == "set"), set_row,
    each(.segments; need("index"; int), need("first"; int), need("last"; int))
  elif $kind == "show-face" then need("kind"; . == "face"), face_row
  elif $kind == "show-export" then need("kind"; . == "export"),
    need("name"; type == "string"), need("status"; type == "string"),
    need("frames"; int)
  elif $kind == "show-run" then need("kind"; . == "run"), run_row,
    need("config"; config), net_rows("curves"),
    (if (.curves | length) == .nets then empty
     else "curves: \(.curves | length) for \(.nets) networks" end)
  elif $kind == "train" then need("run"; type == "string"),
    need("status"; type == "string"), need("epochs"; int),
    need("best_valid_mse"; num_or_null), net_rows("nets")
  elif $kind == "eval" or $kind == "show-eval" then need("kind"; . == "eval"),
    need("run"; type == "string"), need("set"; type == "string"), report
  elif $kind == "eval-sync" or $kind == "show-sync" then
    need("kind"; . == "sync"), need("track"; type == "string"),
    need("set"; type == "string"), need("overall"; type == "object"),
    (.overall | need("coherence"; type == "number"), need("z"; num_or_null),
        need("p"; num_or_null), need("lag_ms"; num_or_null),
        need("null"; type == "object")),
    need("utterances"; type == "array")
  elif $kind == "cv" or $kind == "show-cv" then need("kind"; . == "cv"),
    need("set"; type == "string"), need("reps"; int),
    need("config"; config), report,
    each(.folds; need("test_rep"; int and . >= 1),
        (if has("valid_rep") then need("valid_rep"; . == null or
            (int and . >= 1)) else empty end), need("rmse"; rmse))
  elif $kind == "compare" then need("set"; type == "string"),
    need("neutral"; type == "object"),
    each(.runs; need("run"; type == "string"), report)
  elif $kind == "render" then need("export"; type == "string"),
    need("format"; type == "string"), need("frames"; int),
    need("path"; type == "string"), need("sheet"; str_or_null),
    each(.sheet_cells; need("label"; str_or_null)),
    need("bad_frames"; type == "array")
  elif $kind == "animate" then need("export"; type == "string"),
    need("format"; type == "string"), need("frames"; int and . > 0),
    need("seconds"; type == "number" and . > 0),
    need("model"; type == "string"), need("track"; type == "string"),
    need("path"; type == "string"), need("sheet"; str_or_null)
  else "unknown kind \($kind)" end;

check($kind)
