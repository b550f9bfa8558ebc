from suspension.cli import main

raise SystemExit(main())
