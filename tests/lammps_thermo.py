"""The thermo table of a LAMMPS log written by `cascade export lammps`'s deck (in.cascade):
the rows between the header "Step Time c_ket c_ker [f_grav] Atoms CPU" and "Loop time",
as dicts of floats keyed by column name. Used by tests/peers_lammps.sh."""


def thermo_rows(path):
    rows, columns = [], None
    for line in open(path):
        f = line.split()
        if f[:2] == ["Step", "Time"]:
            columns = f
            continue
        if columns is None or not f:
            continue
        if f[0] == "Loop":
            break
        if len(f) == len(columns):
            try:
                rows.append({c: float(v) for c, v in zip(columns, f)})
            except ValueError:
                continue  # a warning line of the same length
    return rows
