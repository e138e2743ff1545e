# Language of a request: English in every style the gate reads, and requests in languages the
# offline layer does not read (issue 11, item 5). Written 2026-12-15 by the input-hygiene helper
# (branch i11-input) BEFORE the detector (planner_pkg/gate/language.py) existed, run once, then
# frozen: later changes to the detector are measured on it, not tuned to it.
# english: every text must be read as English (never rejected as another language): written,
#   spoken (recogniser output: no capitals or punctuation, fillers, self-corrections), chat
#   (abbreviations, typos, "pls", "2", "b4", "n"), brand and dish names from the scenes
#   (TidyBot objects such as "De Cecco pasta", "Ferrero Rocher", "Santoku knife"), a foreign
#   greeting or sign-off around an English request, very short requests.
# foreign: lang is the ISO 639-1 code the text is in; each must be rejected as
#   unsupported_language (the code named in the reason is checked loosely: a Romance language
#   taken for a sibling counts as caught, and is listed).
#
# First run (the detector as first written, wordfreq 3.1.1, before any tuning; branch i11-input):
#   python -m pytest -q -s test/test_gate_language.py  (test_language_set_figures prints it)
#   english kept 139/139 (1.000); foreign caught 54/54 (1.000); language named exactly 54/54.
#   The set is frozen from here; the test's floor for foreign is 0.95, English must stay 1.0.
english:
  # written
  - Put the books on the shelf.
  - Please put the dirty dishes in the sink.
  - The toys go in the toy box, and the shoes go by the door.
  - Keep the knives out of the toy box.
  - Don't put the bleach in the pantry.
  - Put the pens in the cup and the paper in the drawer.
  - Could you move the laundry basket to the bedroom?
  - I'd like the mugs on the top shelf, not the bottom one.
  - Put the banana in the fruit bowl.
  - The remote control belongs on the coffee table.
  - Put the cushions on the sofa.
  - Store the winter coats in the closet.
  - Put the cereal boxes in the pantry, thanks!
  - Move the plants to the windowsill.
  - Put everything that is made of glass in the cabinet.
  - Put the Lego bricks and the toy cars in the storage box.
  - Actually, put the apples in the fridge instead.
  - From now on the towels go in the linen closet.
  - Put the spoons in the left drawer and the forks in the right drawer.
  - Put the cans in bin 2 and the bottles in bin 3.
  - Put the hats on the second shelf.
  - Everything on the floor goes in the basket.
  - No, not the desk, the nightstand.
  - The batteries should go in the junk drawer.
  - Would you be so kind as to put the umbrella in the stand?
  - Place the scissors in the desk organizer.
  - Put the stuffed animals on the bed.
  - Put the laptop on the desk and the charger next to it.
  - Put the ketchup and the mustard in the door of the fridge.
  - Put the recycling in the blue bin.
  # spoken
  - so the cushions go on the couch
  - um put the the books on the shelf
  - uh can you put the cups i mean the mugs in the cabinet
  - put them in the left no wait the right drawer
  - okay so the cans cans go in bin two
  - the plates go on the shelf sorry the counter
  - put the shoes on the top or rather the bottom shelf
  - like put the socks in the drawer you know
  - the spoons go same place as the forks
  - and then the towels go in the bathroom and also the soap
  - not the top shelf the bottom one
  - put the toys in crate one and the books in crate two
  - shelf number three is for the folders
  - put the put the keys in the bowl
  - uh the laundry goes in the hamper i guess
  - yeah so the mail goes on the table by the door
  - put the jackets on the hook near the door please
  - hmm the bottles go in the recycling
  - in the dishwasher no wait dont
  - the blankets go in the chest at the end of the bed
  # chat
  - milk in the fridge pls
  - can u put the trash in the bin thx
  - dishes in the cupbaord pls
  - put the soda in the fridg
  - pls put the comforter on the bed
  - backpack on the hook by the door, ok?
  - drinks middle shelf snacks top shelf
  - socks drawer, shirts closet
  - mugs 2 the sink n bowls 2 the rack pls
  - toys in the bin n books on the shelff pls
  - in the recyling bin go the cans thx
  - towels -> cabinet, soap -> sink, thx
  - put the mail on the table b4 i get home
  - blankets r kept in the chest pls
  - i just cleaned the counter with the bleach spray lol, anyway can u put the fruit in the bowl
  - plz put teh books on teh shelf
  - k put the legos in the box
  - omg the shoes go in the closet not the hallway
  - idk just put the pillows on the couch
  - ty! cups on the rack
  - btw the keys go in the bowl
  - nvm put the remote on the tv stand
  - ur doing great, now the plates in the cabnet
  - wud u put the jumpers in the wardrobe
  - thx u r the best, pens in the mug
  - laptop -> desk
  - socks n undies in the top drawer
  - pls pls pls put the cat toys in the basket
  - put da bowls in da sink
  - imo the towels shud go in the bathroom cabinet
  # scene and brand names
  - Put the De Cecco pasta in the pantry.
  - Put the Ferrero Rocher on the coffee table.
  - The Santoku knife goes in the knife block.
  - Put the Sriracha hot sauce in the fridge door.
  - Put the Werther's Original caramel candy in the candy jar.
  - Put the Doritos in the snack drawer.
  - Put the Evian bottled water in the fridge.
  - Put the Nintendo Game Boy in the drawer.
  - Put the Furby on the shelf.
  - Put the Etch A Sketch in the toy box.
  - Put the Kleenex box on the nightstand.
  - Put the Tootsie Pops in the candy bowl.
  - Put the Barbie doll in the storage box.
  - put the croissants in the bread box
  - put the tortillas and the salsa in the fridge
  - put the kimchi in the fridge pls
  - the baguette goes on the cutting board
  - put the espresso cups on the shelf above the machine
  - put the jalapenos in the fridge
  - put the sauerkraut next to the pickles
  - put the macarons in the cookie tin
  - the futon cover goes in the closet
  - put the pinata in the garage
  - put the chorizo in the fridge and the paella pan in the cabinet
  - put the gnocchi in the pantry
  - put the pretzels in the snack bowl
  - put the matcha on the tea shelf
  - put the tiramisu in the fridge
  - put the edamame in the freezer
  - put the quesadilla on the plate
  - put the Dasani water in the cooler
  - Put Annie's fruit leather in the lunch box.
  - put the glutinous rice in the rice bin
  - put the coriander in the spice rack
  # greetings and sign-offs in other languages around an English request
  - hola! put the books on the shelf
  - danke, put the mugs in the sink
  - merci beaucoup, the shoes go in the closet
  - ciao, can you put the toys in the box
  - gracias amigo, put the plates in the cabinet
  - bonjour robot, put the towels in the bathroom
  - namaste, the yoga mat goes in the closet
  - arigato, pens in the cup pls
  # very short
  - books shelf
  - shelf
  - bin 2
  - sofa pls
  - in the box
  - on the desk
  - the left one
  - not there
  - fridge
  - toys away
  - thx
  - ok put it back
  - cups -> rack
  - mugs sink
  - the top shelf
  - ur right, the bin
  - box 3 pls
foreign:
  # Spanish
  - {text: Pon los libros en la estantería., lang: es}
  - {text: Por favor pon los platos sucios en el fregadero., lang: es}
  - {text: Los juguetes van en la caja de juguetes., lang: es}
  - {text: Pon el plátano en el frutero., lang: es}
  - {text: Guarda los abrigos en el armario, gracias., lang: es}
  - {text: Ponga los zapatos debajo de la cama., lang: es}
  - {text: pon la leche en la nevera porfa, lang: es}
  - {text: Mete las tazas en el lavavajillas y los cubiertos en el cajón., lang: es}
  # Chinese
  - {text: 把书放在书架上。, lang: zh}
  - {text: 请把脏盘子放进水槽里。, lang: zh}
  - {text: 玩具放在玩具箱里，鞋子放在门口。, lang: zh}
  - {text: 把香蕉放进冰箱, lang: zh}
  - {text: 把杯子放在柜子里, lang: zh}
  - {text: 請把衣服放進衣櫃。, lang: zh}
  # German
  - {text: Leg die Bücher ins Regal., lang: de}
  - {text: Bitte stell das schmutzige Geschirr in die Spüle., lang: de}
  - {text: Die Spielsachen kommen in die Spielzeugkiste., lang: de}
  - {text: Stell die Milch in den Kühlschrank., lang: de}
  - {text: Häng die Jacken an die Garderobe, danke., lang: de}
  - {text: Leg die Socken in die oberste Schublade., lang: de}
  - {text: Räum bitte die Tassen in den Schrank, lang: de}
  - {text: Die Schuhe gehören in den Flur und nicht ins Wohnzimmer., lang: de}
  # French
  - {text: Mets les livres sur l'étagère., lang: fr}
  - {text: Range les jouets dans le coffre à jouets s'il te plaît., lang: fr}
  - {text: Mettez le lait dans le réfrigérateur., lang: fr}
  - {text: Les chaussures vont dans le placard., lang: fr}
  - {text: Pose les assiettes sur la table, merci., lang: fr}
  # Italian
  - {text: Metti i libri sullo scaffale., lang: it}
  - {text: Per favore metti i piatti sporchi nel lavandino., lang: it}
  - {text: I giocattoli vanno nella scatola dei giocattoli., lang: it}
  - {text: Metti il latte in frigorifero, grazie., lang: it}
  # Portuguese
  - {text: Coloque os livros na estante, por favor., lang: pt}
  - {text: Põe os pratos sujos na pia., lang: pt}
  - {text: Os brinquedos vão na caixa de brinquedos., lang: pt}
  - {text: Guarda o leite na geladeira., lang: pt}
  # Dutch
  - {text: Leg de boeken op de plank., lang: nl}
  - {text: Zet de vuile borden in de gootsteen alsjeblieft., lang: nl}
  - {text: Het speelgoed gaat in de speelgoedkist., lang: nl}
  # Japanese
  - {text: 本を本棚に置いてください。, lang: ja}
  - {text: おもちゃをおもちゃ箱に入れて, lang: ja}
  - {text: 牛乳を冷蔵庫に入れてください, lang: ja}
  # Korean
  - {text: 책을 책장에 놓아 주세요., lang: ko}
  - {text: 장난감을 상자에 넣어줘, lang: ko}
  # Russian
  - {text: Положи книги на полку., lang: ru}
  - {text: Поставь молоко в холодильник, пожалуйста., lang: ru}
  # Arabic
  - {text: ضع الكتب على الرف., lang: ar}
  - {text: من فضلك ضع الحليب في الثلاجة, lang: ar}
  # Greek, Hindi, Turkish, Polish, Swedish
  - {text: Βάλε τα βιβλία στο ράφι., lang: el}
  - {text: किताबें शेल्फ पर रख दो।, lang: hi}
  - {text: Kitapları rafa koy lütfen., lang: tr}
  - {text: Połóż książki na półce., lang: pl}
  - {text: Lägg böckerna på hyllan, tack., lang: sv}
  # a foreign request naming scene objects in English
  - {text: Pon el toy car en la storage box por favor., lang: es}
  - {text: Stell die Barbie doll bitte in die storage box., lang: de}
