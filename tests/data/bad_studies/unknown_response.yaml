suspensions: [eccentric]
scenario: leyni
responses: [wheel_acc_max_ms2, kin_max_eror_pct]
