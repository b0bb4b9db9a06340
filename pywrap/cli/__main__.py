import sys

from wxavoid.pywrap.cli import main

sys.exit(main())
