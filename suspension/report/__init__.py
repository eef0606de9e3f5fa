"""The report layer: reproduction rows, command-line tables and JSON, assembled from the quantities the
physics returns.

It sits above :mod:`suspension.system` and below :mod:`suspension.views`: a report module imports the
physics (vehicle, machine, drive, rig, system), turns its results into rows (plain ``dict`` objects of numbers and
strings), and formats them with :mod:`.tables`. No physics module formats a table or builds a report row.

* :mod:`.tables` — the shared formatting: :func:`~.tables.format_table` and :func:`~.tables.as_json`;
* :mod:`.reproduce` — ``python -m suspension reproduce``: the paper's numbers beside ours;
* :mod:`.vehicle`, :mod:`.machine`, :mod:`.drive`, :mod:`.rig` — the reproduction rows and chapter tables of those domains;
* :mod:`.design` — ``python -m suspension design``: the lightest actuator per cooling beside the prototype;
* :mod:`.closed_loop` — the tables of the closed loop of paper Fig. 5 (drive against ideal, energy);
* :mod:`.control` — ``python -m suspension control``: controllers on ISO 8608 roads;
* :mod:`.system` — ``python -m suspension system``: the corner as a whole, road to battery.
"""
