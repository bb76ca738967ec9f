import sys

from bipedsim.cli import main

sys.exit(main())
